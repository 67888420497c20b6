// The kd-tree node decoder (kd_node_decode.h): fields, bit ranges, meanings, and the round trip
// encode(decode(node)) == node for every node of real trees.
#include <gtest/gtest.h>

#include <bit>

#include "assets/procedural.h"
#include "core/kdtree/kd_build.h"
#include "core/kdtree/kd_node_decode.h"

using namespace accelscope;

TEST(KdNodeDecode, InnerNodeFields) {
    const KdNode n = KdNode::make_inner(1, 0.25f, 1234);
    EXPECT_EQ(n.flags_and_offset, (1234u << 2) | 1u);
    EXPECT_EQ(n.word, 0x3e800000u);
    const auto f = decode_kd_node(n);
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[0].name, "axis/leaf");
    EXPECT_EQ(f[0].hi, 1u);
    EXPECT_EQ(f[0].lo, 0u);
    EXPECT_EQ(f[0].bits, "01");
    EXPECT_EQ(f[0].meaning, "split y");
    EXPECT_EQ(f[1].name, "right child");
    EXPECT_EQ(f[1].raw, 1234u);
    EXPECT_EQ(f[1].bits.size(), 30u);
    EXPECT_EQ(f[1].meaning, "1234");
    EXPECT_EQ(f[2].name, "split");
    EXPECT_EQ(f[2].word, 1u);
    EXPECT_EQ(f[2].raw, 0x3e800000u);
    EXPECT_EQ(f[2].meaning, "0.25 (0x3e800000)");
    EXPECT_EQ(format_kd_node(n),
              "axis/leaf [1:0] = 01 -> split y\n"
              "right child [31:2] = 1234 -> 1234\n"
              "split [31:0] = 0x3e800000 -> 0.25 (0x3e800000)\n");
}

TEST(KdNodeDecode, LeafFields) {
    const KdNode n = KdNode::make_leaf(77, 5);
    EXPECT_TRUE(n.is_leaf());
    const auto f = decode_kd_node(n);
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[0].bits, "11");
    EXPECT_EQ(f[0].meaning, "leaf");
    EXPECT_EQ(f[1].name, "primitive count");
    EXPECT_EQ(f[1].raw, 5u);
    EXPECT_EQ(f[1].bits, std::string(27, '0') + "101");
    EXPECT_EQ(f[2].name, "prim offset");
    EXPECT_EQ(f[2].raw, 77u);
    EXPECT_EQ(format_kd_node(n),
              "axis/leaf [1:0] = 11 -> leaf\n"
              "primitive count [31:2] = 5 -> 5\n"
              "prim offset [31:0] = 77 -> 77\n");
}

TEST(KdNodeDecode, RoundTripEveryNodeOfATree) {
    const KdTree t = build_kdtree(make_random_soup(3000, 2), KdBuildParams{});
    size_t wrong = 0;
    for (const KdNode& n : t.nodes) {
        const auto back = encode_kd_node(decode_kd_node(n));
        wrong += !back || !(*back == n) ||
                 decode_kd_node(*back)[2].meaning != decode_kd_node(n)[2].meaning;
    }
    EXPECT_EQ(wrong, 0u);
    // Extremes of the 30-bit field and special floats.
    for (const KdNode& n :
         {KdNode::make_inner(2, -0.0f, KdNode::kMaxIndex),
          KdNode::make_leaf(0xffffffffu, KdNode::kMaxIndex), KdNode::make_inner(0, 1e-38f, 1)}) {
        const auto back = encode_kd_node(decode_kd_node(n));
        ASSERT_TRUE(back);
        EXPECT_EQ(*back, n);
    }
    EXPECT_EQ(decode_kd_node(KdNode::make_inner(2, -0.0f, 3))[2].meaning, "-0 (0x80000000)");
}

TEST(KdNodeDecode, EncodeRejectsBadFields) {
    auto f = decode_kd_node(KdNode::make_inner(0, 1.0f, 9));
    auto bad = f;
    bad[0].raw = 4;  // does not fit 2 bits
    EXPECT_FALSE(encode_kd_node(bad));
    bad = f;
    bad.pop_back();
    EXPECT_FALSE(encode_kd_node(bad));
    bad = f;
    bad[1].lo = 3;
    EXPECT_FALSE(encode_kd_node(bad));
    bad = f;
    bad[1].raw = 1u << 30;
    EXPECT_FALSE(encode_kd_node(bad));
    // Editing a field's raw value encodes the edit.
    auto edit = f;
    edit[0].raw = 2;
    edit[1].raw = 42;
    const auto n = encode_kd_node(edit);
    ASSERT_TRUE(n);
    EXPECT_EQ(n->axis(), 2u);
    EXPECT_EQ(n->right(), 42u);
    EXPECT_EQ(n->split(), 1.0f);
}
