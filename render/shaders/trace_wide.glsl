// The wide BVH kernel (docs/algorithms.md section 7.1), after trace_common.glsl, for WIDTH 4 or 8:
// core/wide/wide_traverse.h's reference traversal, which the SIMD kernels also follow. A node's
// used lanes are tested in lane order; closest hit: the hit lanes sorted by (entry distance bits
// with the lane bits cleared | lane), the nearest entered, the others pushed farthest first and
// culled on pop; any hit: the lowest hit lane first. Leaves are blocks of primitive ids.

struct WideNode {
    float bmin[3 * WIDTH];  // [axis][lane]
    float bmax[3 * WIDTH];
    uint child[WIDTH];
    uint pad[WIDTH];  // pad[0]: the used lanes
};

struct TriBlock {
    float v[9 * WIDTH];  // the triangles' vertices, SoA (the CPU kernels read them)
    uint prim[WIDTH];
};

layout(std430, binding = 2) readonly buffer Nodes { WideNode nodes[]; };
layout(std430, binding = 3) readonly buffer Blocks { TriBlock blocks[]; };

const uint kEmpty = 0xffffffffu;
const uint kLeafBit = 0x80000000u;
const uint kCountShift = 25u;
const uint kFirstMask = (1u << kCountShift) - 1u;

bool is_leaf(uint ref) { return (ref & kLeafBit) != 0u; }

// Tests a leaf's primitives block by block, lane by lane; true when an any-hit query is answered.
bool test_leaf(uint ref) {
    const uint first = ref & kFirstMask;
    const uint last = first + ((ref & ~kLeafBit) >> kCountShift) + 1u;
    uint k = first;
    for (; k < last; ++k)
        for (int l = 0; l < WIDTH; ++l) {
            const uint prim = blocks[k].prim[l];
            if (prim != kEmpty && test_prim(prim)) return true;
        }
    if (k < last) g_cut = true;
    return false;
}

bool lane_box(uint n, int l, float hi, out float t_enter) {
    const vec3 lo_corner = vec3(nodes[n].bmin[l], nodes[n].bmin[WIDTH + l],
                                nodes[n].bmin[2 * WIDTH + l]);
    const vec3 hi_corner = vec3(nodes[n].bmax[l], nodes[n].bmax[WIDTH + l],
                                nodes[n].bmax[2 * WIDTH + l]);
    return box_test(lo_corner, hi_corner, g_tmin, hi, t_enter);
}

bool traverse() {
    uint stack_ref[STACK_SIZE];
    float stack_t[STACK_SIZE];
    int sp = 0;
    uint ref = 0u;
    for (uint step = 0u; step < kMaxSteps; ++step) {
        if (!is_leaf(ref)) {
            const float hi = u_any ? g_tmax : cull_distance();
            uint keys[WIDTH];
            float t_entry[WIDTH];
            int count = 0;
            for (int l = 0; l < WIDTH; ++l) {
                t_entry[l] = 0.0;
                if (nodes[ref].child[l] == kEmpty) continue;
                float t0;
                const bool h = lane_box(ref, l, hi, t0);
                t_entry[l] = t0;
                if (h)
                    keys[count++] = u_any ? uint(l)
                                          : (floatBitsToUint(t0) & ~uint(WIDTH - 1)) | uint(l);
            }
            if (!u_any) {  // insertion sort, as wide_order::sort
                int i = 1;
                for (; i < count; ++i) {
                    const uint k = keys[i];
                    int j = i - 1;
                    while (j >= 0 && keys[j] > k) {
                        keys[j + 1] = keys[j];
                        --j;
                    }
                    if (j >= 0 && keys[j] > k) g_cut = true;
                    keys[j + 1] = k;
                }
                if (i < count) g_cut = true;
            }
            if (count > 0) {
                if (sp + count - 1 > STACK_SIZE) {  // reported, never dropped
                    g_overflow = true;
                    return false;
                }
                int i = count - 1;
                for (; i > 0; --i) {
                    const uint l = keys[i] & uint(WIDTH - 1);
                    stack_ref[sp] = nodes[ref].child[l];
                    stack_t[sp] = t_entry[l];
                    ++sp;
                }
                if (i > 0) g_cut = true;
                ref = nodes[ref].child[keys[0] & uint(WIDTH - 1)];
                continue;
            }
        } else if (test_leaf(ref)) {
            return true;
        }
        bool found = false;
        while (sp > 0) {
            --sp;
            if (u_any || stack_t[sp] <= cull_distance()) {
                ref = stack_ref[sp];
                found = true;
                break;
            }
        }
        if (!found) return sp == 0;  // sp > 0: the pop loop was cut
    }
    return false;
}
