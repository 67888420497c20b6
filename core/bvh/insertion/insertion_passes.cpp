#include "core/bvh/insertion/insertion_passes.h"

#include <cmath>

#include "core/bvh/insertion/inefficiency.h"

namespace accelscope {

std::vector<uint32_t> select_insertion_batch(const DynamicBvh& t, const InsertionOptParams& p,
                                             std::mt19937_64& rng, const std::vector<uint8_t>* skip,
                                             std::vector<float>* area_scratch) {
    std::vector<uint32_t> cand;
    cand.reserve(t.nodes.size() / 2);
    // Every node's area in the same sequential pass: the measures then look their children up in
    // this 4-byte array rather than in the 40-byte nodes (on the 871k dragon's tree 7 MB instead
    // of 70 MB; docs/bhh-measurements.md). The same floats as Aabb::area, so the same ranking.
    // (A random sample needs none.)
    const bool measured = p.measure != InsertionMeasure::Random;
    std::vector<float> own;
    std::vector<float>& area = area_scratch ? *area_scratch : own;
    area.resize(measured ? t.nodes.size() : 0);
    size_t inner = 0;
    for (uint32_t i = 0; i < t.nodes.size(); ++i) {
        if (measured) area[i] = t.nodes[i].box.area();
        if (t.nodes[i].is_leaf()) continue;
        ++inner;
        if (i != t.root && !(skip && (*skip)[i])) cand.push_back(i);
    }
    if (cand.empty()) return cand;
    size_t k = p.batch_count > 0 ? size_t(p.batch_count)
                                 : size_t(std::llround(p.batch_fraction * double(inner)));
    k = std::clamp<size_t>(k, 1, cand.size());
    if (p.measure == InsertionMeasure::Random) {
        for (size_t i = 0; i < k; ++i) {  // partial Fisher-Yates
            std::uniform_int_distribution<size_t> pick(i, cand.size() - 1);
            std::swap(cand[i], cand[pick(rng)]);
        }
        cand.resize(k);
        return cand;
    }
    struct Scored {
        double m;
        uint32_t node;
    };
    std::vector<Scored> scored(cand.size());
    for (size_t i = 0; i < cand.size(); ++i) {
        const DynNode& d = t.nodes[cand[i]];
        scored[i] = {inefficiency(area[cand[i]], area[d.child[0]], area[d.child[1]], p.measure),
                     cand[i]};
    }
    const auto first = [](const Scored& a, const Scored& b) {
        return a.m > b.m || (a.m == b.m && a.node < b.node);
    };
    std::nth_element(scored.begin(), scored.begin() + (k - 1), scored.end(), first);
    scored.resize(k);
    std::sort(scored.begin(), scored.end(), first);
    std::vector<uint32_t> batch(k);
    for (size_t i = 0; i < k; ++i) batch[i] = scored[i].node;
    return batch;
}

}  // namespace accelscope
