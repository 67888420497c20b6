// The binary BVH kernels (docs/algorithms.md section 7), after trace_common.glsl: one invocation
// per ray, `stack` (distance-ordered children, a per-thread stack with the farther child's entry
// distance, culled on pop) or, with TRAVERSAL_STACKLESS, HDW11's stack-less walk over parent
// links (its near child by the split axis and the ray's sign). Each follows its CPU traversal
// (core/bvh/traverse/) test for test, so hits and counts are the CPU's.

struct BvhNode {
    vec3 bmin;
    uint first;  // inner: left child; leaf: offset into prim_index
    vec3 bmax;
    uint count_axis;  // count << 2 | split axis
};

layout(std430, binding = 2) readonly buffer Nodes { BvhNode nodes[]; };
layout(std430, binding = 3) readonly buffer Parents { uint parents[]; };
layout(std430, binding = 4) readonly buffer PrimIndex { uint prim_index[]; };

const int kStackSize = 128;  // kBvhStackSize: above the builders' depth limit, cannot overflow

uint leaf_count(uint n) { return nodes[n].count_axis >> 2; }

// Tests a leaf's primitives in order; true when an any-hit query is answered.
bool test_leaf(uint n) {
    const uint first = nodes[n].first, count = leaf_count(n);
    uint i = 0u;
    for (; i < count; ++i)
        if (test_prim(prim_index[first + i])) return true;
    if (i < count) g_cut = true;
    return false;
}

#ifndef TRAVERSAL_STACKLESS

bool traverse() {
    float t0;
    if (!box_test(nodes[0].bmin, nodes[0].bmax, g_tmin, g_t, t0)) return true;
    uint stack_node[kStackSize];
    float stack_t[kStackSize];
    int sp = 0;
    uint current = 0u;
    for (uint step = 0u; step < kMaxSteps; ++step) {
        bool descend = false;
        if (leaf_count(current) != 0u) {
            if (test_leaf(current)) return true;
        } else {
            const uint l = nodes[current].first, r = l + 1u;
            const float hi = u_any ? g_tmax : cull_distance();
            float tl, tr;
            const bool hl = box_test(nodes[l].bmin, nodes[l].bmax, g_tmin, hi, tl);
            const bool hr = box_test(nodes[r].bmin, nodes[r].bmax, g_tmin, hi, tr);
            if (hl && hr) {
                // Closest hit: nearer child first; any hit: the left one, as on the CPU.
                const bool left_first = u_any || tl <= tr;
                stack_node[sp] = left_first ? r : l;
                stack_t[sp] = left_first ? tr : tl;
                ++sp;
                current = left_first ? l : r;
                descend = true;
            } else if (hl || hr) {
                current = hl ? l : r;
                descend = true;
            }
        }
        if (descend) continue;
        bool found = false;
        while (sp > 0) {
            --sp;
            if (u_any || stack_t[sp] <= cull_distance()) {
                current = stack_node[sp];
                found = true;
                break;
            }
        }
        if (!found) return sp == 0;  // sp > 0: the pop loop was cut
    }
    return false;  // the step budget ran out
}

#else

uint near_child(uint n) {
    const uint axis = nodes[n].count_axis & 3u;
    return nodes[n].first + (g_neg[axis] ? 1u : 0u);
}

uint sibling(uint n) { return (n & 1u) != 0u ? n + 1u : n - 1u; }

bool traverse() {
    const float hi0 = u_any ? g_tmax : cull_distance();
    float t0;
    if (!box_test(nodes[0].bmin, nodes[0].bmax, g_tmin, hi0, t0)) return true;
    if (leaf_count(0u) != 0u) {
        test_leaf(0u);
        return true;
    }
    uint current = near_child(0u);
    int state = 0;  // 0 fromParent, 1 fromSibling, 2 fromChild
    for (uint step = 0u; step < kMaxSteps; ++step) {
        if (state == 2) {
            if (current == 0u) return true;
            const uint parent = parents[current];
            if (current == near_child(parent)) {
                current = sibling(current);
                state = 1;
            } else {
                current = parent;
            }
            continue;
        }
        const float hi = u_any ? g_tmax : cull_distance();
        const bool h = box_test(nodes[current].bmin, nodes[current].bmax, g_tmin, hi, t0);
        const bool leaf = leaf_count(current) != 0u;
        if (h && !leaf) {
            current = near_child(current);
            state = 0;
            continue;
        }
        if (h && test_leaf(current)) return true;
        if (state == 0) {
            current = sibling(current);
            state = 1;
        } else {
            current = parents[current];
            state = 2;
        }
    }
    return false;
}

#endif
