#pragma once
// The top-down recursion every BVH builder of ALGORITHMS.md section 4 shares. A builder supplies
// only its split rule (a "chooser"); this file owns the node layout, leaf-size and depth limits,
// the fallback split, the oneTBB parallel recursion, progress and cancellation.
//
// Chooser contract: `SplitResult operator()(const SplitRequest&) const`, thread-safe. It may
// reorder req.ids; it returns mid = number of primitives that go left (ids[0, mid) left,
// ids[mid, n) right), or mid = 0 to ask for a leaf. The framework overrides a leaf request when
// the node holds more than max_leaf primitives (and the depth limit allows a split) with an
// object-median split, and it rejects a split that leaves one side empty the same way.
#include "core/bvh/build_params.h"
#include "core/bvh/build_prims.h"
#include "core/bvh/bvh.h"
#include "core/job.h"

#include <tbb/parallel_invoke.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <numeric>
#include <span>

namespace accelscope {

struct SplitRequest {
    std::span<uint32_t> ids;  // this node's primitives, reorderable by the chooser
    const BuildPrims& prims;
    Aabb bounds;           // union of the primitives' boxes
    Aabb centroid_bounds;  // union of their centroids
    uint32_t depth;
};

struct RangeBounds {
    Aabb bounds, centroids;
    void grow(const Aabb& box, const glm::vec3& centroid) {
        bounds.grow(box);
        centroids.grow(centroid);
    }
};

struct SplitResult {
    uint32_t mid = 0;   // 0 = leaf
    uint32_t axis = 0;  // split axis, stored in the inner node
    // A chooser that partitions with its own loop can fill the children's bounds on the way and
    // spare the framework a pass over the primitives.
    bool has_child_bounds = false;
    RangeBounds left, right;
};

namespace detail {

// Box and centroid box of ids (parallel for big ranges).
inline RangeBounds range_bounds(std::span<const uint32_t> ids, const BuildPrims& prims,
                                bool parallel) {
    auto accumulate = [&](size_t b, size_t e, RangeBounds acc) {
        for (size_t i = b; i < e; ++i) acc.grow(prims.boxes[ids[i]], prims.centroids[ids[i]]);
        return acc;
    };
    if (!parallel || ids.size() < (1u << 15)) return accumulate(0, ids.size(), RangeBounds{});
    return tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, ids.size(), 1 << 13), RangeBounds{},
        [&](const tbb::blocked_range<size_t>& r, RangeBounds acc) {
            return accumulate(r.begin(), r.end(), acc);
        },
        [](RangeBounds a, const RangeBounds& b) {
            a.bounds.grow(b.bounds);
            a.centroids.grow(b.centroids);
            return a;
        });
}

// Object median on the longest centroid axis: always produces two non-empty halves.
inline SplitResult median_split(std::span<uint32_t> ids, const BuildPrims& prims,
                                const Aabb& centroid_bounds) {
    const uint32_t axis = static_cast<uint32_t>(centroid_bounds.longest_axis());
    const uint32_t mid = static_cast<uint32_t>(ids.size() / 2);
    std::nth_element(ids.begin(), ids.begin() + mid, ids.end(), [&](uint32_t a, uint32_t b) {
        const float ca = prims.centroids[a][axis], cb = prims.centroids[b][axis];
        return ca < cb || (ca == cb && a < b);  // total order: deterministic result
    });
    SplitResult r;
    r.mid = mid;
    r.axis = axis;
    return r;
}

// Renumbers nodes into depth-first order (pairs stay adjacent, at odd indices), so that the
// result does not depend on how the parallel recursion interleaved its node allocations.
inline void relayout_depth_first(const BvhNode* in, std::vector<BvhNode>& out) {
    out[0] = in[0];
    uint32_t next = 1;
    std::vector<uint32_t> stack{0};  // indices into `out` whose children still need copying
    while (!stack.empty()) {
        const uint32_t o = stack.back();
        stack.pop_back();
        if (out[o].is_leaf()) continue;
        const uint32_t old_left = out[o].first;
        out[o].first = next;
        out[next] = in[old_left];
        out[next + 1] = in[old_left + 1];
        next += 2;
        stack.push_back(out[o].first + 1);  // right after left: left subtree laid out first
        stack.push_back(out[o].first);
    }
}

}  // namespace detail

template <class Chooser>
Bvh build_top_down(const BuildPrims& prims, const BvhBuildParams& params, const Chooser& choose,
                   const JobControl& job = {}) {
    Bvh bvh;
    const uint32_t n = static_cast<uint32_t>(prims.size());
    if (n == 0) return bvh;
    bvh.prim_index.resize(n);
    std::iota(bvh.prim_index.begin(), bvh.prim_index.end(), 0u);
    // Uninitialised scratch for the at most 2n-1 nodes (BvhNode is trivial): only the nodes the
    // build writes are ever touched, and no time goes into zeroing memory that is overwritten.
    std::unique_ptr<BvhNode[]> nodes(new BvhNode[2 * size_t(n) - 1]);
    std::atomic<uint32_t> next_pair{1};
    std::atomic<uint64_t> done{0};
    std::atomic<uint64_t> reported{0};
    const uint64_t report_step = std::max<uint64_t>(1, n / 100);
    constexpr uint32_t kParallelGrain = 4096;

    auto make_leaf = [&](uint32_t node, uint32_t begin, uint32_t end, const Aabb& b) {
        nodes[node] = BvhNode::make_leaf(b, begin, end - begin);
        const uint64_t d = done.fetch_add(end - begin) + (end - begin);
        uint64_t r = reported.load();
        if (d >= r + report_step && reported.compare_exchange_strong(r, d))
            job.report(double(d) / n);
    };

    auto recurse = [&](auto& self, uint32_t node, uint32_t begin, uint32_t end,
                       const RangeBounds& rb, uint32_t depth) -> void {
        const uint32_t count = end - begin;
        std::span<uint32_t> ids(bvh.prim_index.data() + begin, count);
        if (count == 1 || depth >= params.max_depth || job.stopped()) {
            make_leaf(node, begin, end, rb.bounds);
            return;
        }
        SplitResult s{};
        if (count > params.min_leaf)
            s = choose(SplitRequest{ids, prims, rb.bounds, rb.centroids, depth});
        if (s.mid == 0 || s.mid >= count) {
            if (count <= params.max_leaf) {
                make_leaf(node, begin, end, rb.bounds);
                return;
            }
            s = detail::median_split(ids, prims, rb.centroids);  // no child bounds: computed below
        }
        const uint32_t left = next_pair.fetch_add(2);
        nodes[node] = BvhNode::make_inner(rb.bounds, left, s.axis);
        const bool par = params.parallel && count >= kParallelGrain;
        const uint32_t mid = begin + s.mid;
        auto left_task = [&] {
            if (!s.has_child_bounds)
                s.left = detail::range_bounds({bvh.prim_index.data() + begin, s.mid}, prims, par);
            self(self, left, begin, mid, s.left, depth + 1);
        };
        auto right_task = [&] {
            if (!s.has_child_bounds)
                s.right = detail::range_bounds({bvh.prim_index.data() + mid, end - mid}, prims, par);
            self(self, left + 1, mid, end, s.right, depth + 1);
        };
        if (par) {
            tbb::parallel_invoke(left_task, right_task);
        } else {
            left_task();
            right_task();
        }
    };

    const RangeBounds root = detail::range_bounds(bvh.prim_index, prims, params.parallel);
    recurse(recurse, 0, 0, n, root, 0);
    if (job.stopped()) return Bvh{};
    const uint32_t node_count = next_pair.load();
    if (params.parallel) {
        bvh.nodes.resize(node_count);
        detail::relayout_depth_first(nodes.get(), bvh.nodes);
    } else {
        bvh.nodes.assign(nodes.get(), nodes.get() + node_count);
    }
    bvh.compute_parents();
    job.report(1.0);
    return bvh;
}

}  // namespace accelscope
