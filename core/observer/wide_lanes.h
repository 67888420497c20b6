#pragma once
// One step of a wide BVH traversal (docs/algorithms.md section 7.1): the node's W child boxes are
// tested against the ray at once, one SIMD lane each; the lanes that hit are visited nearest
// first (closest hit: ordered by entry distance, wide_order.h) or in lane order (any hit). The
// traversal reports it after the lanes' box tests; the stepper shows which lanes hit and the order.
#include <bit>
#include <cstdint>

#include "core/observer/events.h"

namespace accelscope {

struct WideLanes {
    static constexpr int kMaxWidth = 8;
    uint8_t width = 0;         // W: 4 or 8
    uint8_t used = 0;          // bit l: lane l holds a child
    uint8_t hit = 0;           // bit l: lane l's box was hit
    bool by_distance = false;  // the hit lanes were ordered by entry distance (else lane order)
    uint8_t order[kMaxWidth] = {};  // the hit lanes, first visited first (popcount(hit) of them)

    int hit_count() const { return std::popcount(unsigned(hit)); }
    // The visit rank of lane l (0: entered next), -1 when it was not hit.
    int rank_of(int l) const {
        for (int i = 0; i < hit_count(); ++i)
            if (order[i] == l) return i;
        return -1;
    }
    friend bool operator==(const WideLanes&, const WideLanes&) = default;
};

// The 16-byte event: flag = hit, state = width | by_distance << 4 | used << 8, a = the order, 3
// bits a lane (24 bits: a small positive float bit pattern, copied bit-exact like NodeInserted's).
inline Event wide_lanes_event(uint32_t node, const WideLanes& w) {
    uint32_t order = 0;
    for (int i = 0; i < w.hit_count(); ++i) order |= uint32_t(w.order[i] & 7u) << (3 * i);
    Event e{EventType::WideLanes,
            w.hit,
            uint16_t(w.width | (w.by_distance ? 16u : 0u) | (unsigned(w.used) << 8)),
            node,
            std::bit_cast<float>(order),
            0.0f};
    return e;
}

inline WideLanes wide_lanes_of(const Event& e) {
    WideLanes w;
    w.width = uint8_t(e.state & 15u);
    w.by_distance = (e.state & 16u) != 0;
    w.used = uint8_t(e.state >> 8);
    w.hit = e.flag;
    const uint32_t order = std::bit_cast<uint32_t>(e.a);
    for (int i = 0; i < w.hit_count() && i < WideLanes::kMaxWidth; ++i)
        w.order[i] = uint8_t((order >> (3 * i)) & 7u);
    return w;
}

}  // namespace accelscope
