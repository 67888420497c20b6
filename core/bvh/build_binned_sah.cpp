#include "core/bvh/build_binned_sah.h"

#include "core/bvh/build_top_down.h"
#include "core/bvh/sah_split.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <limits>

namespace accelscope {

namespace {

struct Bins {
    std::vector<Aabb> boxes;        // [axis * nbins + bin]
    std::vector<uint32_t> counts;   // same indexing
    explicit Bins(uint32_t nbins = 0) : boxes(3 * size_t(nbins)), counts(3 * size_t(nbins), 0) {}
    void reset(uint32_t nbins) {
        boxes.assign(3 * size_t(nbins), Aabb{});
        counts.assign(3 * size_t(nbins), 0);
    }
    void merge(const Bins& o) {
        for (size_t i = 0; i < boxes.size(); ++i) {
            boxes[i].grow(o.boxes[i]);
            counts[i] += o.counts[i];
        }
    }
};

// Maps a centroid coordinate to its bin (Wald 2007, eq. 1), clamped for the max boundary.
struct BinMapping {
    glm::vec3 origin, scale;
    uint32_t nbins;
    uint32_t bin(const glm::vec3& c, int axis) const {
        const int b = static_cast<int>((c[axis] - origin[axis]) * scale[axis]);
        return static_cast<uint32_t>(std::clamp(b, 0, int(nbins) - 1));
    }
};

}  // namespace

Bvh build_binned_sah(const BuildPrims& prims, const BvhBuildParams& params, const JobControl& job) {
    const uint32_t nbins = params.bins;
    auto choose = [&](const SplitRequest& req) -> SplitResult {
        const auto n = static_cast<uint32_t>(req.ids.size());
        const glm::vec3 ext = req.centroid_bounds.extent();
        BinMapping map{req.centroid_bounds.min, glm::vec3(0.0f), nbins};
        for (int a = 0; a < 3; ++a)
            map.scale[a] = ext[a] > 0.0f ? float(nbins) * (1.0f - 1e-6f) / ext[a] : 0.0f;

        auto bin_range = [&](size_t b, size_t e, Bins bins) {
            for (size_t i = b; i < e; ++i) {
                const uint32_t id = req.ids[i];
                const glm::vec3& c = req.prims.centroids[id];
                for (int a = 0; a < 3; ++a) {
                    const uint32_t k = a * nbins + map.bin(c, a);
                    bins.boxes[k].grow(req.prims.boxes[id]);
                    ++bins.counts[k];
                }
            }
            return bins;
        };
        // Per-thread scratch: small nodes (most of them) must not pay for heap allocations.
        thread_local Bins bins;
        thread_local std::vector<float> right_area;
        thread_local std::vector<uint32_t> right_count;
        bins.reset(nbins);
        right_area.resize(nbins);
        right_count.resize(nbins);
        if (params.parallel && n >= (1u << 15)) {
            bins = tbb::parallel_reduce(
                tbb::blocked_range<size_t>(0, n, 1 << 13), Bins(nbins),
                [&](const tbb::blocked_range<size_t>& r, Bins acc) {
                    return bin_range(r.begin(), r.end(), std::move(acc));
                },
                [](Bins a, const Bins& b) {
                    a.merge(b);
                    return a;
                });
        } else {
            bins = bin_range(0, n, std::move(bins));
        }

        // Sweep the bins-1 planes of each axis: suffix areas/counts right to left, then evaluate.
        const float inv_area = 1.0f / req.bounds.area();
        float best_cost = std::numeric_limits<float>::infinity();
        int best_axis = -1;
        uint32_t best_plane = 0;
        for (int a = 0; a < 3; ++a) {
            if (ext[a] <= 0.0f) continue;
            const Aabb* bb = &bins.boxes[a * nbins];
            const uint32_t* bc = &bins.counts[a * nbins];
            Aabb acc;
            uint32_t cnt = 0;
            for (uint32_t b = nbins - 1; b > 0; --b) {
                acc.grow(bb[b]);
                cnt += bc[b];
                right_area[b] = acc.area();
                right_count[b] = cnt;
            }
            acc = Aabb{};
            cnt = 0;
            for (uint32_t p = 1; p < nbins; ++p) {  // plane p: bins [0, p) left, [p, nbins) right
                acc.grow(bb[p - 1]);
                cnt += bc[p - 1];
                if (cnt == 0 || right_count[p] == 0) continue;
                const float cost = sah_split_cost(params.cost, inv_area, acc.area(), cnt,
                                                  right_area[p], right_count[p]);
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = a;
                    best_plane = p;
                }
            }
        }
        if (best_axis < 0) return {};
        if (best_cost >= sah_leaf_cost(params.cost, n) && n <= params.max_leaf) return {};
        // Partition in place (Hoare-style, like std::partition) and gather both children's
        // bounds in the same pass.
        SplitResult res;
        res.axis = static_cast<uint32_t>(best_axis);
        res.has_child_bounds = true;
        auto goes_left = [&](uint32_t id) {
            return map.bin(req.prims.centroids[id], best_axis) < best_plane;
        };
        size_t lo = 0, hi = n;
        while (true) {
            while (lo < hi && goes_left(req.ids[lo])) {
                res.left.grow(req.prims.boxes[req.ids[lo]], req.prims.centroids[req.ids[lo]]);
                ++lo;
            }
            while (lo < hi && !goes_left(req.ids[hi - 1])) {
                --hi;
                res.right.grow(req.prims.boxes[req.ids[hi]], req.prims.centroids[req.ids[hi]]);
            }
            if (lo >= hi) break;
            std::swap(req.ids[lo], req.ids[hi - 1]);
        }
        res.mid = static_cast<uint32_t>(lo);
        return res;
    };
    return build_top_down(prims, params, choose, job);
}

}  // namespace accelscope
