#include "core/kdtree/kd_node_decode.h"

#include <bit>
#include <cstdio>

namespace accelscope {

namespace {

std::string binary(uint32_t v, uint32_t width) {
    std::string s(width, '0');
    for (uint32_t i = 0; i < width; ++i)
        if (v >> i & 1u) s[width - 1 - i] = '1';
    return s;
}

KdNodeField field(const char* name, uint32_t word, uint32_t hi, uint32_t lo, uint32_t raw,
                  std::string meaning) {
    return KdNodeField{name, word, hi, lo, raw, binary(raw, hi - lo + 1), std::move(meaning)};
}

std::string float_text(uint32_t bits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g (0x%08x)", double(std::bit_cast<float>(bits)), bits);
    return buf;
}

}  // namespace

std::vector<KdNodeField> decode_kd_node(const KdNode& node) {
    static const char* kAxis[] = {"split x", "split y", "split z", "leaf"};
    const uint32_t flags = node.flags_and_offset & 3u;
    const uint32_t upper = node.flags_and_offset >> 2;
    std::vector<KdNodeField> f;
    f.push_back(field("axis/leaf", 0, 1, 0, flags, kAxis[flags]));
    if (node.is_leaf()) {
        f.push_back(field("primitive count", 0, 31, 2, upper, std::to_string(upper)));
        f.push_back(field("prim offset", 1, 31, 0, node.word, std::to_string(node.word)));
    } else {
        f.push_back(field("right child", 0, 31, 2, upper, std::to_string(upper)));
        f.push_back(field("split", 1, 31, 0, node.word, float_text(node.word)));
    }
    return f;
}

std::optional<KdNode> encode_kd_node(const std::vector<KdNodeField>& fields) {
    std::optional<uint32_t> flags, upper, word;
    for (const KdNodeField& f : fields) {
        const uint32_t width = f.hi - f.lo + 1;
        if (f.hi < f.lo || f.hi > 31 || (width < 32 && (f.raw >> width) != 0)) return std::nullopt;
        if (f.word == 0 && f.hi == 1 && f.lo == 0)
            flags = f.raw;
        else if (f.word == 0 && f.hi == 31 && f.lo == 2)
            upper = f.raw;
        else if (f.word == 1 && f.hi == 31 && f.lo == 0)
            word = f.raw;
        else
            return std::nullopt;
    }
    if (!flags || !upper || !word) return std::nullopt;
    return KdNode{*upper << 2 | *flags, *word};
}

std::string format_kd_node(const KdNode& node) {
    std::string s;
    for (const KdNodeField& f : decode_kd_node(node)) {
        s += f.name + " [" + std::to_string(f.hi) + ":" + std::to_string(f.lo) + "] = ";
        if (f.name == "split") {
            char hex[16];
            std::snprintf(hex, sizeof hex, "0x%08x", f.raw);
            s += hex;
        } else {
            s += f.bits.size() > 8 ? std::to_string(f.raw) : f.bits;
        }
        s += " -> " + f.meaning + "\n";
    }
    return s;
}

}  // namespace accelscope
