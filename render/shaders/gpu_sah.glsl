// VBHH13's top-down binned-SAH BVH build (Vinkler, Bittner, Havran, Hapala 2013; docs/algorithms.md
// section 10) through the task pool (task_pool.glsl, compiled before this part; render/gpu_sah.cpp).
//
// A task is one node of the tree in one phase. A small node (at most CHUNK primitives) is one
// step for one workgroup: bin, choose the split, partition, push both children. A large node
// has two phases of CHUNK-primitive work chunks that any workgroups take at once: BIN (each chunk
// bins its primitives into the task's bins with atomics) and PARTITION (each chunk moves its
// primitives to their side); the workgroup finishing a phase's last chunk runs the phase's
// serial step (choose the split and push the PARTITION task; push the children).

#define PER 16
#define CHUNK (WG * PER)
#define MAX_BINS 32
#define BIN_WORDS 13  // count, box (6 ordered uints), centroid box (6)
#define SLOT_BIN_WORDS (3 * MAX_BINS * BIN_WORDS)
// A large task's slot: its bins, then its children's bounds.
#define SLOT_WORDS (SLOT_BIN_WORDS + 2 * BIN_WORDS)

const uint INVALID = POOL_INVALID;
const float INF = uintBitsToFloat(0x7f800000u);
const uint PHASE_SMALL = 0u, PHASE_BIN = 1u, PHASE_PARTITION = 2u;

struct Box {
    float lo[3];
    float hi[3];
};

// A task record's payload (the pool's record holds its phase and chunks).
struct Task {
    uint node, begin, end, depth;
    uint parity;  // the ids of [begin, end) are in ids[parity]
    uint phase;   // PHASE_*, as published
    uint bins;    // the slot of a large task's bins
    uint split;   // axis << 16 | plane (PARTITION), or INVALID: split in half by index
    uint left;    // primitives going left (PARTITION)
    uint cursor_l, cursor_r;
    float cb[6];  // centroid bounds
};

struct OutNode {  // BvhNode (core/bvh/bvh.h)
    vec3 bmin;
    uint first;
    vec3 bmax;
    uint count_axis;
};

layout(std430, binding = 0) readonly buffer PrimBoxes { Box prim_box[]; };
layout(std430, binding = 1) coherent buffer Globals {
    uint node_count, bins_next;
    uint rb[12];  // the root's box and centroid box (ordered uints), PASS_BOUNDS
};
layout(std430, binding = 2) coherent buffer Ids0 { uint ids0[]; };
layout(std430, binding = 3) coherent buffer Ids1 { uint ids1[]; };
layout(std430, binding = 4) coherent buffer Final { uint prim_index[]; };
layout(std430, binding = 5) coherent buffer Tasks { Task task[]; };
layout(std430, binding = 6) coherent buffer Bins { uint bin_pool[]; };
layout(std430, binding = 7) coherent buffer Out { OutNode out_node[]; };
// Per node: the phase kind that built it (PHASE_SMALL or PHASE_BIN).
layout(std430, binding = 8) coherent buffer NodeKind { uint node_kind[]; };

uniform uint u_n;
uniform uint u_bin_slots;
uniform uint u_bins;
uniform uint u_max_leaf, u_min_leaf, u_max_depth;
uniform float u_kt, u_ki;

uint ordered(float f) {
    const uint b = floatBitsToUint(f);
    return (b & 0x80000000u) != 0u ? ~b : b | 0x80000000u;
}
float unordered(uint u) { return uintBitsToFloat((u & 0x80000000u) != 0u ? u & 0x7fffffffu : ~u); }

vec3 lo_of(Box b) { return vec3(b.lo[0], b.lo[1], b.lo[2]); }
vec3 hi_of(Box b) { return vec3(b.hi[0], b.hi[1], b.hi[2]); }
vec3 centroid_of(uint p) { return 0.5 * (lo_of(prim_box[p]) + hi_of(prim_box[p])); }
float area(vec3 lo, vec3 hi) {
    const vec3 d = max(hi - lo, vec3(0.0));
    return 2.0 * (d.x * d.y + d.y * d.z + d.z * d.x);
}
uint get_id(uint parity, uint i) { return parity == 0u ? ids0[i] : ids1[i]; }
void put_id(uint parity, uint i, uint v) {
    if (parity == 0u)
        ids0[i] = v;
    else
        ids1[i] = v;
}

// The empty value of a bin word: count 0, box minima +inf and maxima -inf (as ordered uints).
uint identity_word(uint f) { return f == 0u ? 0u : ((f - 1u) % 6u < 3u ? 0xffffffffu : 0u); }

// A task record of node `node` over [begin, end), nothing of it done yet.
Task new_task(uint node, uint begin, uint end, uint depth, uint parity) {
    Task r;
    r.node = node;
    r.begin = begin;
    r.end = end;
    r.depth = depth;
    r.parity = parity;
    r.phase = end - begin > CHUNK ? PHASE_BIN : PHASE_SMALL;
    r.bins = INVALID;
    r.split = INVALID;
    r.left = 0u;
    r.cursor_l = 0u;
    r.cursor_r = 0u;
    return r;
}

// A small task is one chunk; a large one has one per CHUNK primitives.
uint chunks_of(Task r) { return r.phase == PHASE_SMALL ? 1u : (r.end - r.begin + CHUNK - 1u) / CHUNK; }

#ifdef PASS_BOUNDS
shared uint s_b[12];
void main() {
    const uint t = gl_LocalInvocationIndex;
    if (t < 12u) s_b[t] = (t % 6u) < 3u ? 0xffffffffu : 0u;
    barrier();
    for (uint k = 0u; k < PER; ++k) {
        const uint i = gl_WorkGroupID.x * CHUNK + k * WG + t;
        if (i >= u_n) break;
        ids0[i] = i;
        const vec3 c = centroid_of(i);
        for (int a = 0; a < 3; ++a) {
            atomicMin(s_b[a], ordered(prim_box[i].lo[a]));
            atomicMax(s_b[3 + a], ordered(prim_box[i].hi[a]));
            atomicMin(s_b[6 + a], ordered(c[a]));
            atomicMax(s_b[9 + a], ordered(c[a]));
        }
    }
    barrier();
    if (t < 12u) {
        if ((t % 6u) < 3u)
            atomicMin(rb[t], s_b[t]);
        else
            atomicMax(rb[t], s_b[t]);
    }
}
#endif

#ifdef PASS_INIT
// The root: node 0 with the scene's box, and its task.
void main() {
    if (gl_LocalInvocationIndex != 0u) return;
    out_node[0].bmin = vec3(unordered(rb[0]), unordered(rb[1]), unordered(rb[2]));
    out_node[0].bmax = vec3(unordered(rb[3]), unordered(rb[4]), unordered(rb[5]));
    Task r = new_task(0u, 0u, u_n, 0u, 0u);
    for (int k = 0; k < 6; ++k) r.cb[k] = unordered(rb[6 + k]);
    if (r.phase == PHASE_BIN) {
        r.bins = 0u;
        bins_next = 1u;
        for (uint w = 0u; w < SLOT_WORDS; ++w) bin_pool[w] = identity_word(w % BIN_WORDS);
    }
    task[0] = r;
    node_count = 1u;
    tail = 1u;
    active_tasks = 1u;
    pool_publish(0u, r.phase, chunks_of(r));
}
#endif

#ifdef PASS_WORKERS

shared uint s_pair, s_slot[2];
// A node's bins, then (from S_CB on) its two children's count, box and centroid box.
shared uint s_bins[SLOT_WORDS];
#define S_CB SLOT_BIN_WORDS
shared uint s_scan[WG];
shared float s_cost[WG];
shared uint s_q[WG];
shared uint s_base_l, s_base_r;

uint bin_index(uint a, uint b, uint w) { return (a * MAX_BINS + b) * BIN_WORDS + w; }
// The centroid's bin on axis a (build_binned_sah.cpp's mapping).
uint bin_of(float c, float lo, float ext) {
    if (!(ext > 0.0)) return 0u;
    const float scale = float(u_bins) * (1.0 - 1e-6) / ext;
    return uint(clamp(int((c - lo) * scale), 0, int(u_bins) - 1));
}

// Merges primitive p (centroid c) into the 13-word record at s_bins[at]: a bin or a child.
void grow_shared_bins(uint at, uint p, vec3 c) {
    const Box b = prim_box[p];
    atomicAdd(s_bins[at], 1u);
    for (uint x = 0u; x < 3u; ++x) {
        atomicMin(s_bins[at + 1u + x], ordered(b.lo[x]));
        atomicMax(s_bins[at + 4u + x], ordered(b.hi[x]));
        atomicMin(s_bins[at + 7u + x], ordered(c[x]));
        atomicMax(s_bins[at + 10u + x], ordered(c[x]));
    }
}
void merge_word(uint g, uint f, uint v) {  // into the bin pool
    if (f == 0u) {
        if (v != 0u) atomicAdd(bin_pool[g], v);
    } else if ((f - 1u) % 6u < 3u) {
        atomicMin(bin_pool[g], v);
    } else {
        atomicMax(bin_pool[g], v);
    }
}

void clear_bins_and_children() {  // the bins in use only (u_bins of MAX_BINS per axis)
    for (uint w = gl_LocalInvocationIndex; w < SLOT_BIN_WORDS; w += WG)
        if ((w / BIN_WORDS) % MAX_BINS < u_bins) s_bins[w] = identity_word(w % BIN_WORDS);
    if (gl_LocalInvocationIndex < 2u * BIN_WORDS)
        s_bins[S_CB + gl_LocalInvocationIndex] =
            identity_word(gl_LocalInvocationIndex % BIN_WORDS);
}

// The SAH over the shared bins: s_q[0] = the best plane (axis * (bins - 1) + plane - 1, the CPU's
// first-best order), s_cost[0] = its area-weighted counts; INVALID where no plane has primitives
// on both sides.
void choose_split(Task tk) {
    const uint t = gl_LocalInvocationIndex;
    const uint planes = u_bins - 1u;
    float best = INF;
    uint bq = INVALID;
    for (uint q = t; q < 3u * planes; q += WG) {
        const uint a = q / planes, p = q % planes + 1u;  // bins [0, p) go left
        if (!(tk.cb[3 + a] - tk.cb[a] > 0.0)) continue;
        vec3 llo = vec3(INF), lhi = vec3(-INF), rlo = llo, rhi = lhi;
        uint nl = 0u, nr = 0u;
        for (uint b = 0u; b < u_bins; ++b) {
            const uint cnt = s_bins[bin_index(a, b, 0u)];
            if (cnt == 0u) continue;
            const vec3 lo = vec3(unordered(s_bins[bin_index(a, b, 1u)]),
                                 unordered(s_bins[bin_index(a, b, 2u)]),
                                 unordered(s_bins[bin_index(a, b, 3u)]));
            const vec3 hi = vec3(unordered(s_bins[bin_index(a, b, 4u)]),
                                 unordered(s_bins[bin_index(a, b, 5u)]),
                                 unordered(s_bins[bin_index(a, b, 6u)]));
            if (b < p) {
                llo = min(llo, lo);
                lhi = max(lhi, hi);
                nl += cnt;
            } else {
                rlo = min(rlo, lo);
                rhi = max(rhi, hi);
                nr += cnt;
            }
        }
        if (nl == 0u || nr == 0u) continue;
        const float rel = area(llo, lhi) * float(nl) + area(rlo, rhi) * float(nr);
        if (rel < best) {
            best = rel;
            bq = q;
        }
    }
    s_cost[t] = best;
    s_q[t] = bq;
    barrier();
    for (uint step = WG / 2u; step > 0u; step >>= 1) {
        if (t < step) {
            const uint o = t + step;
            if (s_cost[o] < s_cost[t] || (s_cost[o] == s_cost[t] && s_q[o] < s_q[t])) {
                s_cost[t] = s_cost[o];
                s_q[t] = s_q[o];
            }
        }
        barrier();
    }
}

// The node's fate from the bins (build_top_down.h's rules with build_binned_sah.cpp's chooser):
// 0 leaf, 1 split at plane s_q[0], 2 split in half by index (no plane: all centroids alike).
uint decide(Task tk) {
    const uint count = tk.end - tk.begin;
    if (count == 1u || tk.depth >= u_max_depth) return 0u;
    if (count <= u_min_leaf) return count <= u_max_leaf ? 0u : 2u;
    choose_split(tk);
    if (s_q[0] == INVALID) return count <= u_max_leaf ? 0u : 2u;
    const OutNode n = out_node[tk.node];
    const float cost = u_kt + u_ki * s_cost[0] / area(n.bmin, n.bmax);
    if (cost >= u_ki * float(count) && count <= u_max_leaf) return 0u;
    return 1u;
}

// Primitives going left of a plane split: the bins below it.
uint left_of_plane() {
    const uint planes = u_bins - 1u;
    const uint a = s_q[0] / planes, p = s_q[0] % planes + 1u;
    uint nl = 0u;
    for (uint b = 0u; b < p; ++b) nl += s_bins[bin_index(a, b, 0u)];
    return nl;
}

bool goes_left(Task tk, uint i, uint id) {
    if (tk.split == INVALID) return i - tk.begin < tk.left;
    const uint planes = u_bins - 1u;
    const uint a = tk.split / planes, p = tk.split % planes + 1u;
    return bin_of(centroid_of(id)[a], tk.cb[a], tk.cb[3 + a] - tk.cb[a]) < p;
}

int longest(vec3 d) { return (d.x >= d.y && d.x >= d.z) ? 0 : (d.y >= d.z ? 1 : 2); }

// The inner node's axis: the plane's, or for a half split the longest centroid axis (the CPU's
// object median's).
uint split_axis(Task sp) {
    if (sp.split != INVALID) return sp.split / (u_bins - 1u);
    return uint(longest(vec3(sp.cb[3], sp.cb[4], sp.cb[5]) - vec3(sp.cb[0], sp.cb[1], sp.cb[2])));
}

// Writes a task record (invocation 0); false on overflow (the build is redone larger).
bool push_task(Task r) {
    const uint rec = pool_reserve();
    if (rec == POOL_INVALID) return false;
    task[rec] = r;
    pool_publish(rec, r.phase, chunks_of(r));
    return true;
}

Task child_task(Task tk, uint node, uint begin, uint end, uint side) {
    Task c = new_task(node, begin, end, tk.depth + 1u, tk.parity ^ 1u);
    for (uint k = 0u; k < 6u; ++k)
        c.cb[k] = unordered(s_bins[S_CB + side * BIN_WORDS + 7u + k]);
    return c;
}

// The children of an inner node whose ids are in place in the other parity, with their bounds
// at s_bins[S_CB]: the node pair, their boxes, a task each (a large child with a cleared slot).
void push_children(Task tk, uint axis, uint kind) {
    const uint t = gl_LocalInvocationIndex;
    const uint nl = s_bins[S_CB + 0];
    if (t == 0u) {
        s_pair = atomicAdd(node_count, 2u);
        for (uint side = 0u; side < 2u; ++side) {
            const uint cnt = side == 0u ? nl : tk.end - tk.begin - nl;
            s_slot[side] = INVALID;
            if (cnt > CHUNK) {
                s_slot[side] = atomicAdd(bins_next, 1u);
                if (s_slot[side] >= u_bin_slots) {
                    atomicExchange(pool_overflow, 1u);
                    s_slot[side] = INVALID;
                }
            }
        }
    }
    barrier();
    for (uint side = 0u; side < 2u; ++side)
        if (s_slot[side] != INVALID)
            for (uint w = t; w < SLOT_WORDS; w += WG)
                bin_pool[s_slot[side] * SLOT_WORDS + w] = identity_word(w % BIN_WORDS);
    memoryBarrierBuffer();
    barrier();
    if (t == 0u) {
        for (uint side = 0u; side < 2u; ++side) {
            const uint at = side * BIN_WORDS;
            const uint c = S_CB + at;
            for (uint x = 0u; x < 3u; ++x) {
                out_node[s_pair + side].bmin[x] = unordered(s_bins[c + 1u + x]);
                out_node[s_pair + side].bmax[x] = unordered(s_bins[c + 4u + x]);
            }
        }
        out_node[tk.node].first = s_pair;
        out_node[tk.node].count_axis = axis;
        node_kind[tk.node] = kind;
        memoryBarrierBuffer();
        const uint mid = tk.begin + nl;
        for (uint side = 0u; side < 2u; ++side) {
            Task c = side == 0u ? child_task(tk, s_pair, tk.begin, mid, 0u)
                                : child_task(tk, s_pair + 1u, mid, tk.end, 1u);
            if (c.phase == PHASE_BIN && s_slot[side] == INVALID) continue;  // overflow: redone
            c.bins = s_slot[side];
            push_task(c);
        }
        pool_retire();
    }
}

void make_leaf(Task tk, uint kind) {
    if (gl_LocalInvocationIndex == 0u) {
        out_node[tk.node].first = tk.begin;
        out_node[tk.node].count_axis = (tk.end - tk.begin) << 2;
        node_kind[tk.node] = kind;
    }
    // The ids into the final order (a leaf at the depth limit may be larger than a chunk).
    for (uint i = tk.begin + gl_LocalInvocationIndex; i < tk.end; i += WG)
        prim_index[i] = get_id(tk.parity, i);
    if (gl_LocalInvocationIndex == 0u) pool_retire();
}

// Which of this invocation's ids (at positions first + k) go left (bit k), growing the
// children's bounds at s_bins[S_CB]; nl: how many.
uint mark_sides(Task sp, uint first, uint ids[PER], out uint nl) {
    uint bits = 0u;
    nl = 0u;
    for (uint k = 0u; k < PER; ++k) {
        if (ids[k] == INVALID) continue;
        const bool left = goes_left(sp, first + k, ids[k]);
        bits |= left ? 1u << k : 0u;
        nl += left ? 1u : 0u;
        grow_shared_bins(S_CB + (left ? 0u : BIN_WORDS), ids[k], centroid_of(ids[k]));
    }
    return bits;
}

// The workgroup's exclusive prefix sum of v (Hillis-Steele in s_scan; s_scan[WG - 1] is the
// total afterwards). Every invocation calls it.
uint exclusive_scan(uint v) {
    const uint t = gl_LocalInvocationIndex;
    s_scan[t] = v;
    barrier();
    for (uint step = 1u; step < WG; step <<= 1) {
        const uint add = t >= step ? s_scan[t - step] : 0u;
        barrier();
        s_scan[t] += add;
        barrier();
    }
    return s_scan[t] - v;
}

// The ids into the other parity: those marked left from at_l on, the others from at_r on.
void move_to_sides(Task tk, uint ids[PER], uint bits, uint at_l, uint at_r) {
    for (uint k = 0u; k < PER; ++k) {
        if (ids[k] == INVALID) continue;
        if ((bits & (1u << k)) != 0u)
            put_id(tk.parity ^ 1u, at_l++, ids[k]);
        else
            put_id(tk.parity ^ 1u, at_r++, ids[k]);
    }
}

// A node of at most CHUNK primitives, wholly by this workgroup.
void small_step(Task tk) {
    const uint t = gl_LocalInvocationIndex;
    clear_bins_and_children();
    barrier();
    uint ids[PER];
    for (uint k = 0u; k < PER; ++k) {
        const uint i = tk.begin + t * PER + k;
        ids[k] = i < tk.end ? get_id(tk.parity, i) : INVALID;
        if (ids[k] == INVALID) continue;
        const vec3 c = centroid_of(ids[k]);
        for (uint a = 0u; a < 3u; ++a)
            grow_shared_bins(bin_index(a, bin_of(c[a], tk.cb[a], tk.cb[3 + a] - tk.cb[a]), 0u),
                             ids[k], c);
    }
    barrier();
    const uint fate = decide(tk);
    if (fate == 0u) {
        make_leaf(tk, PHASE_SMALL);
        return;
    }
    Task sp = tk;
    sp.split = fate == 1u ? s_q[0] : INVALID;
    sp.left = fate == 1u ? left_of_plane() : (tk.end - tk.begin) / 2u;
    uint nl;
    const uint bits = mark_sides(sp, tk.begin + t * PER, ids, nl);
    const uint before_l = exclusive_scan(nl);
    move_to_sides(tk, ids, bits, tk.begin + before_l,
                  tk.begin + sp.left + (t * PER - before_l));
    memoryBarrierBuffer();
    barrier();
    push_children(tk, split_axis(sp), PHASE_SMALL);
}

void bin_chunk(uint rec, Task tk, uint chunk) {
    const uint t = gl_LocalInvocationIndex;
    clear_bins_and_children();
    barrier();
    for (uint k = 0u; k < PER; ++k) {
        const uint i = tk.begin + chunk * CHUNK + k * WG + t;
        if (i >= tk.end) break;
        const uint id = get_id(tk.parity, i);
        const vec3 c = centroid_of(id);
        for (uint a = 0u; a < 3u; ++a)
            grow_shared_bins(bin_index(a, bin_of(c[a], tk.cb[a], tk.cb[3 + a] - tk.cb[a]), 0u), id,
                             c);
    }
    barrier();
    const uint slot = tk.bins * SLOT_WORDS;
    for (uint w = t; w < SLOT_BIN_WORDS; w += WG)
        merge_word(slot + w, w % BIN_WORDS, s_bins[w]);
    if (!pool_last_chunk(rec)) return;
    // The serial step: the split from every chunk's bins, then the PARTITION task.
    for (uint w = t; w < SLOT_BIN_WORDS; w += WG) s_bins[w] = bin_pool[slot + w];
    barrier();
    const uint fate = decide(tk);
    if (fate == 0u) {  // only at the depth limit: a large node always splits
        make_leaf(tk, PHASE_BIN);
        return;
    }
    if (t == 0u) {
        Task p = tk;
        p.phase = PHASE_PARTITION;
        p.split = fate == 1u ? s_q[0] : INVALID;
        p.left = fate == 1u ? left_of_plane() : (tk.end - tk.begin) / 2u;
        push_task(p);
        pool_retire();
    }
}

void partition_chunk(uint rec, Task tk, uint chunk) {
    const uint t = gl_LocalInvocationIndex;
    if (t < 2u * BIN_WORDS) s_bins[S_CB + t] = identity_word(t % BIN_WORDS);
    barrier();
    uint ids[PER];
    const uint first = tk.begin + chunk * CHUNK + t * PER;
    for (uint k = 0u; k < PER; ++k)
        ids[k] = first + k < tk.end ? get_id(tk.parity, first + k) : INVALID;
    uint nl;
    const uint bits = mark_sides(tk, first, ids, nl);
    const uint before_l = exclusive_scan(nl);
    const uint chunk_l = s_scan[WG - 1u];
    const uint chunk_n = min(tk.end, tk.begin + (chunk + 1u) * CHUNK) - (tk.begin + chunk * CHUNK);
    if (t == 0u) {
        s_base_l = atomicAdd(task[rec].cursor_l, chunk_l);
        s_base_r = atomicAdd(task[rec].cursor_r, chunk_n - chunk_l);
    }
    barrier();
    const uint mine_before = min(t * PER, chunk_n);  // this chunk's keys before invocation t
    move_to_sides(tk, ids, bits, tk.begin + s_base_l + before_l,
                  tk.begin + tk.left + s_base_r + (mine_before - before_l));
    barrier();
    const uint area_at = tk.bins * SLOT_WORDS + SLOT_BIN_WORDS;
    if (t < 2u * BIN_WORDS) merge_word(area_at + t, t % BIN_WORDS, s_bins[S_CB + t]);
    if (!pool_last_chunk(rec)) return;
    if (t < 2u * BIN_WORDS) s_bins[S_CB + t] = bin_pool[area_at + t];
    barrier();
    push_children(tk, split_axis(tk), PHASE_BIN);
}

void run_task(uint rec, uint chunk, uint phase) {
    const Task tk = task[rec];
    if (phase == PHASE_SMALL)
        small_step(tk);
    else if (phase == PHASE_BIN)
        bin_chunk(rec, tk, chunk);
    else
        partition_chunk(rec, tk, chunk);
}

void main() { pool_main(); }
#endif
