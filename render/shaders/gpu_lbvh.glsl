// The GPU LBVH (Karras 2012; docs/algorithms.md section 10), one pass per define, each a
// compute dispatch of render/gpu_lbvh.cpp. The passes write what the CPU LBVH writes
// (core/bvh/build/build_lbvh.cpp) for the same Morton codes: the radix tree over the sorted
// (code, id) keys, subtrees of at most max-leaf primitives (or at max-depth) as leaves, laid out
// depth first with sibling pairs adjacent, and the same boxes.

struct Box {
    float lo[3];
    float hi[3];
};

struct RadixNode {
    uint first, last;  // the sorted keys it covers
    uint left, right;  // children: an inner node, or a key | LEAF
    uint parent;       // INVALID for the root
    uint split_bit;    // 63 - the common prefix of its keys (the CPU key's bit)
    uint depth;
    uint size;  // nodes of its collapsed subtree in the output (1: it is a leaf there)
};

// BvhNode (core/bvh/bvh.h): 32 bytes, std430 packs the uint into the vec3's fourth word.
struct OutNode {
    vec3 bmin;
    uint first;
    vec3 bmax;
    uint count_axis;
};

const uint LEAF = 0x80000000u;
const uint INVALID = 0xffffffffu;

layout(std430, binding = 0) readonly buffer PrimBoxes { Box prim_box[]; };
// Centroid bounds as order-preserving uints (atomicMin/Max), the emitted inner node count, the
// sort's total of zeros of the current bit.
layout(std430, binding = 1) coherent buffer Globals {
    uint cmin[3];
    uint cmax[3];
    uint emitting;
    uint zeros;
};
layout(std430, binding = 2) buffer KeysIn { uint key_in[]; };
layout(std430, binding = 3) buffer IdsIn { uint id_in[]; };
layout(std430, binding = 4) buffer KeysOut { uint key_out[]; };
layout(std430, binding = 5) buffer IdsOut { uint id_out[]; };
layout(std430, binding = 6) buffer Blocks { uint block_zeros[]; };
layout(std430, binding = 7) coherent buffer Radix { RadixNode rnode[]; };
layout(std430, binding = 8) coherent buffer RadixBoxes { Box rbox[]; };
layout(std430, binding = 9) coherent buffer Flags { uint flag[]; };
layout(std430, binding = 10) buffer LeafParents { uint leaf_parent[]; };
layout(std430, binding = 11) writeonly buffer Out { OutNode out_node[]; };

uniform uint u_n;         // primitives
uniform uint u_bit;       // SORT_*: the bit of this pass
uniform uint u_blocks;    // SORT_*: blocks of SORT_BLOCK keys
uniform uint u_max_leaf;  // LAYOUT, BOTTOM_UP
uniform uint u_max_depth;

uint ordered(float f) {
    const uint b = floatBitsToUint(f);
    return (b & 0x80000000u) != 0u ? ~b : b | 0x80000000u;
}
float unordered(uint u) {
    return uintBitsToFloat((u & 0x80000000u) != 0u ? u & 0x7fffffffu : ~u);
}

vec3 box_min(Box b) { return vec3(b.lo[0], b.lo[1], b.lo[2]); }
vec3 box_max(Box b) { return vec3(b.hi[0], b.hi[1], b.hi[2]); }

#if defined(PASS_BOUNDS) || defined(PASS_MORTON)
layout(local_size_x = 256) in;
vec3 prim_centroid(uint i) { return 0.5 * (box_min(prim_box[i]) + box_max(prim_box[i])); }
#endif

#ifdef PASS_BOUNDS
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= u_n) return;
    const vec3 c = prim_centroid(i);
    for (int a = 0; a < 3; ++a) {
        atomicMin(cmin[a], ordered(c[a]));
        atomicMax(cmax[a], ordered(c[a]));
    }
}
#endif

#ifdef PASS_MORTON
// core/geometry/morton.h spread_bits10 and morton30, ported (GLSL cannot include the C++).
uint spread(uint v) {
    v &= 0x3ffu;
    v = (v | v << 16) & 0x030000ffu;
    v = (v | v << 8) & 0x0300f00fu;
    v = (v | v << 4) & 0x030c30c3u;
    v = (v | v << 2) & 0x09249249u;
    return v;
}
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= u_n) return;
    const vec3 lo = vec3(unordered(cmin[0]), unordered(cmin[1]), unordered(cmin[2]));
    const vec3 hi = vec3(unordered(cmax[0]), unordered(cmax[1]), unordered(cmax[2]));
    const vec3 ext = max(hi - lo, vec3(1e-30));
    const vec3 u = clamp((prim_centroid(i) - lo) / ext, 0.0, 1.0);
    const uvec3 q = min(uvec3(u * 1024.0), uvec3(1023u));
    key_out[i] = spread(q.x) << 2 | spread(q.y) << 1 | spread(q.z);
    id_out[i] = i;
}
#endif

// The sort: a stable split on one bit per pass (LSD radix, 30 passes), in blocks of SORT_BLOCK
// keys (256 invocations of 4): count each block's zeros, scan the counts, scatter.
#define SORT_THREADS 256
#define SORT_PER 4
#define SORT_BLOCK (SORT_THREADS * SORT_PER)

#if defined(PASS_SORT_SCAN) || defined(PASS_SORT_SCATTER)
shared uint s_scan[SORT_THREADS];
// The workgroup's inclusive prefix sum of `v` (Hillis-Steele; every invocation calls it).
uint inclusive_scan(uint t, uint v) {
    s_scan[t] = v;
    barrier();
    for (uint step = 1u; step < SORT_THREADS; step <<= 1) {
        const uint add = t >= step ? s_scan[t - step] : 0u;
        barrier();
        s_scan[t] += add;
        barrier();
    }
    return s_scan[t];
}
#endif

#ifdef PASS_SORT_COUNT
layout(local_size_x = SORT_THREADS) in;
shared uint s_zeros;
void main() {
    if (gl_LocalInvocationIndex == 0u) s_zeros = 0u;
    barrier();
    const uint base = gl_WorkGroupID.x * SORT_BLOCK + gl_LocalInvocationIndex * SORT_PER;
    uint z = 0u;
    for (uint k = 0u; k < SORT_PER; ++k)
        if (base + k < u_n && ((key_in[base + k] >> u_bit) & 1u) == 0u) ++z;
    atomicAdd(s_zeros, z);
    barrier();
    if (gl_LocalInvocationIndex == 0u) block_zeros[gl_WorkGroupID.x] = s_zeros;
}
#endif

#ifdef PASS_SORT_SCAN
// One workgroup: the blocks' zeros become their exclusive prefix sums; `zeros` the total.
layout(local_size_x = SORT_THREADS) in;
void main() {
    const uint t = gl_LocalInvocationIndex;
    const uint per = (u_blocks + SORT_THREADS - 1u) / SORT_THREADS;
    uint sum = 0u;
    for (uint k = 0u; k < per; ++k) {
        const uint b = t * per + k;
        if (b < u_blocks) sum += block_zeros[b];
    }
    const uint inclusive = inclusive_scan(t, sum);
    uint at = inclusive - sum;  // exclusive
    for (uint k = 0u; k < per; ++k) {
        const uint b = t * per + k;
        if (b < u_blocks) {
            const uint z = block_zeros[b];
            block_zeros[b] = at;
            at += z;
        }
    }
    if (t == SORT_THREADS - 1u) zeros = inclusive;
}
#endif

#ifdef PASS_SORT_SCATTER
layout(local_size_x = SORT_THREADS) in;
void main() {
    const uint t = gl_LocalInvocationIndex;
    const uint block = gl_WorkGroupID.x;
    const uint base = block * SORT_BLOCK + t * SORT_PER;
    uint bits[SORT_PER];
    uint z = 0u;
    for (uint k = 0u; k < SORT_PER; ++k) {
        bits[k] = base + k < u_n ? (key_in[base + k] >> u_bit) & 1u : 1u;
        z += 1u - bits[k];
    }
    uint zeros_before = block_zeros[block] + inclusive_scan(t, z) - z;  // before key `base`
    for (uint k = 0u; k < SORT_PER; ++k) {
        const uint i = base + k;
        if (i >= u_n) break;
        // Ones before key i: the keys before it less the zeros before it.
        const uint dst = bits[k] == 0u ? zeros_before : zeros + (i - zeros_before);
        key_out[dst] = key_in[i];
        id_out[dst] = id_in[i];
        zeros_before += 1u - bits[k];
    }
}
#endif

#if defined(PASS_TREE) || defined(PASS_DEPTH) || defined(PASS_BOTTOM_UP) || defined(PASS_LAYOUT)
layout(local_size_x = 256) in;
#endif

#ifdef PASS_TREE
// The common prefix of the CPU's 64-bit keys (code << 32 | id) i and j; -1 outside [0, n).
int delta(int i, int j) {
    if (j < 0 || j >= int(u_n)) return -1;
    const uint a = key_in[i] ^ key_in[j];
    if (a != 0u) return 31 - findMSB(a);
    return 32 + 31 - findMSB(id_in[i] ^ id_in[j]);
}
// Karras 2012, Figure 4, as build_radix_tree on the CPU.
void main() {
    const int i = int(gl_GlobalInvocationID.x);
    if (i >= int(u_n) - 1) return;
    const int d = delta(i, i + 1) > delta(i, i - 1) ? 1 : -1;
    const int delta_min = delta(i, i - d);
    int l_max = 2;
    while (delta(i, i + l_max * d) > delta_min) l_max *= 2;
    int l = 0;
    for (int step = l_max / 2; step >= 1; step /= 2)
        if (delta(i, i + (l + step) * d) > delta_min) l += step;
    const int j = i + l * d;
    const int delta_node = delta(i, j);
    int s = 0;
    int step = l;
    do {
        step = (step + 1) / 2;
        if (delta(i, i + (s + step) * d) > delta_node) s += step;
    } while (step > 1);
    const int gamma = i + s * d + min(d, 0);
    const int lo = min(i, j), hi = max(i, j);
    rnode[i].first = uint(lo);
    rnode[i].last = uint(hi);
    rnode[i].left = uint(gamma) | (lo == gamma ? LEAF : 0u);
    rnode[i].right = uint(gamma + 1) | (hi == gamma + 1 ? LEAF : 0u);
    rnode[i].split_bit = uint(63 - delta_node);
    if (lo == gamma)
        leaf_parent[gamma] = uint(i);
    else
        rnode[gamma].parent = uint(i);
    if (hi == gamma + 1)
        leaf_parent[gamma + 1] = uint(i);
    else
        rnode[gamma + 1].parent = uint(i);
    if (i == 0) rnode[0].parent = INVALID;
    flag[i] = 0u;
}
#endif

#ifdef PASS_DEPTH
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i + 1u >= u_n) return;
    uint depth = 0u;
    for (uint p = rnode[i].parent; p != INVALID; p = rnode[p].parent) ++depth;
    rnode[i].depth = depth;
}
#endif

#if defined(PASS_BOTTOM_UP) || defined(PASS_LAYOUT)
bool emits(uint i) {  // an inner node of the output
    return rnode[i].last - rnode[i].first + 1u > u_max_leaf && rnode[i].depth < u_max_depth;
}
Box child_box(uint c) { return (c & LEAF) != 0u ? prim_box[id_in[c & ~LEAF]] : rbox[c]; }
uint child_size(uint c) { return (c & LEAF) != 0u ? 1u : rnode[c].size; }
#endif

#ifdef PASS_BOTTOM_UP
// From every key up: the second of two children to arrive finishes their parent (Karras 2012,
// section 4): its box, and the size of its collapsed subtree.
void main() {
    const uint k = gl_GlobalInvocationID.x;
    if (k >= u_n) return;
    uint p = leaf_parent[k];
    while (p != INVALID) {
        memoryBarrierBuffer();
        if (atomicAdd(flag[p], 1u) == 0u) return;  // the sibling's subtree is not done yet
        memoryBarrierBuffer();
        const Box a = child_box(rnode[p].left), b = child_box(rnode[p].right);
        Box m;
        for (int x = 0; x < 3; ++x) {
            m.lo[x] = min(a.lo[x], b.lo[x]);
            m.hi[x] = max(a.hi[x], b.hi[x]);
        }
        rbox[p] = m;
        rnode[p].size =
            emits(p) ? 1u + child_size(rnode[p].left) + child_size(rnode[p].right) : 1u;
        p = rnode[p].parent;
    }
}
#endif

#ifdef PASS_LAYOUT
// The output slot of every radix node the output keeps (the root, and every child of an
// emitting node), by the depth-first order of the CPU's stack: an emitting node P's children
// take the next two free slots base(P), base(P) + 1 when it is reached; its left subtree is
// laid out before its right child is reached. So base(left) = base(P) + 2 and base(right) =
// base(P) + 1 + size(left), walked up from each node to the root (base(root) = 1).
uint base_of(uint x) {  // x: an emitting inner node
    uint b = 1u;
    for (uint p = rnode[x].parent; p != INVALID; p = rnode[p].parent) {
        b += rnode[p].left == x ? 2u : 1u + child_size(rnode[p].left);
        x = p;
    }
    return b;
}
int axis_of_bit(uint bit) {  // build_lbvh.cpp axis_of_bit
    if (bit < 32u) return -1;
    return 2 - int((bit - 32u) % 3u);
}
int longest_axis(vec3 d) { return (d.x >= d.y && d.x >= d.z) ? 0 : (d.y >= d.z ? 1 : 2); }

void emit(uint slot, Box b, uint first, uint count_axis) {
    out_node[slot].bmin = box_min(b);
    out_node[slot].first = first;
    out_node[slot].bmax = box_max(b);
    out_node[slot].count_axis = count_axis;
}

// Invocation x < n - 1: inner node x; x >= n - 1: key x - (n - 1).
void main() {
    const uint x = gl_GlobalInvocationID.x;
    if (x >= 2u * u_n - 1u) return;
    const bool key = x >= u_n - 1u;
    const uint id = key ? (x - (u_n - 1u)) | LEAF : x;
    const uint parent = key ? leaf_parent[x - (u_n - 1u)] : rnode[x].parent;
    if (parent != INVALID && !emits(parent)) return;  // inside a leaf of the output
    uint slot = 0u;
    if (parent != INVALID) {
        const uint b = base_of(parent);
        slot = rnode[parent].left == id ? b : b + 1u;
    }
    if (key) {
        emit(slot, prim_box[id_in[x - (u_n - 1u)]], x - (u_n - 1u), 1u << 2);
    } else if (emits(x)) {
        atomicAdd(emitting, 1u);
        const Box b = rbox[x];
        const int hint = axis_of_bit(rnode[x].split_bit);
        const uint axis = uint(hint >= 0 ? hint : longest_axis(box_max(b) - box_min(b)));
        emit(slot, b, base_of(x), axis);
    } else {
        emit(slot, rbox[x], rnode[x].first, (rnode[x].last - rnode[x].first + 1u) << 2);
    }
}
#endif
