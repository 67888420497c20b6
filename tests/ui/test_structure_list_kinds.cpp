// The structure list with BVHs, kd-trees and grids side by side: each is built (build_structure)
// with its statistics, named by kind and serial, replaced and removed like a BVH; the build
// controller builds the kind the Structure panel chose. The node inspector's kd-tree view decodes
// the node as core decode_kd_node does, and its grid view shows the cell's references.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "assets/procedural.h"
#include "core/grid/grid_build.h"
#include "core/kdtree/kd_build.h"
#include "ui/build_controller.h"
#include "ui/build_structure.h"
#include "ui/grid_cell_view.h"
#include "ui/kd_node_view.h"

using namespace accelscope;

namespace {

AccelBuildParams of_kind(StructureKind k) {
    AccelBuildParams p;
    p.kind = k;
    return p;
}

TEST(StructureListKinds, MixedKindsAreNamedByKindAndSerial) {
    const Scene scene = make_sphere(3000);
    StructureList list;
    const BuiltStructure& b = list.add(build_structure(scene, of_kind(StructureKind::Bvh)));
    EXPECT_EQ(b.name, "BVH binned-sah #1");
    const BuiltStructure& k = list.add(build_structure(scene, of_kind(StructureKind::Kdtree)));
    EXPECT_EQ(k.name, "kd-tree SAH #2");
    ASSERT_TRUE(k.kd);
    EXPECT_FALSE(k.empty());
    ASSERT_TRUE(k.summary.kd);
    EXPECT_EQ(k.summary.nodes, k.kd->nodes.size());
    EXPECT_EQ(k.summary.cost, compute_kd_stats(*k.kd, k.kd_params.cost).sah_cost);
    const BuiltStructure& g = list.add(build_structure(scene, of_kind(StructureKind::Grid)));
    EXPECT_EQ(g.name, "grid #3");
    ASSERT_TRUE(g.grid && g.summary.grid);
    EXPECT_EQ(g.summary.nodes, g.grid->cell_count());
    EXPECT_EQ(g.summary.leaves, g.summary.grid->nonempty_cells);
    EXPECT_EQ(list.active_index(), 2u);
    EXPECT_EQ(list.active()->kind, StructureKind::Grid);

    // A BVH added without its summary (the replay adds BVHs so) gets one from its statistics.
    BuiltStructure bare;
    bare.bvh = list.items()[0].bvh;
    bare.stats = list.items()[0].stats;
    const BuiltStructure& named = list.add(std::move(bare));
    ASSERT_TRUE(named.summary.bvh);
    EXPECT_EQ(named.summary.nodes, named.stats.nodes);
    EXPECT_EQ(named.summary.cost, named.stats.sah_cost);
}

TEST(StructureListKinds, ReplaceAndRemoveAcrossKinds) {
    const Scene scene = make_sphere(2000);
    StructureList list;
    list.add(build_structure(scene, of_kind(StructureKind::Bvh)));
    list.add(build_structure(scene, of_kind(StructureKind::Kdtree)));
    const uint32_t kd_serial = list.active_serial();
    list.set_active(0);
    // Auto-rebuild into the kd-tree's place with a grid: the grid takes its index and is active.
    const BuiltStructure& g =
        list.replace(kd_serial, build_structure(scene, of_kind(StructureKind::Grid)));
    EXPECT_EQ(g.name, "grid #3");
    EXPECT_EQ(list.size(), 2u);
    EXPECT_EQ(list.active_index(), 1u);
    EXPECT_EQ(list.items()[0].kind, StructureKind::Bvh);
    list.remove(0);
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list.active()->kind, StructureKind::Grid);
    EXPECT_EQ(list.active()->name, "grid #3");
}

TEST(StructureListKinds, StoppedBuildIsEmpty) {
    const Scene scene = make_sphere(2000);
    std::stop_source stop;
    stop.request_stop();
    JobControl job;
    job.stop = stop.get_token();
    for (StructureKind k : structure_kinds())
        EXPECT_TRUE(build_structure(scene, of_kind(k), job).empty());
}

TEST(StructureListKinds, ControllerBuildsTheChosenKind) {
    using namespace std::chrono_literals;
    const Scene scene = make_sphere(4000);
    ExplorerState state;
    BuildController c(scene);
    state.kind = StructureKind::Kdtree;
    state.kd_params.empty_bonus = 0.5f;
    state.build_requested = true;
    c.update(state);
    const auto end = std::chrono::steady_clock::now() + 60s;
    while ((state.build_running || state.structures.empty()) &&
           std::chrono::steady_clock::now() < end) {
        std::this_thread::sleep_for(2ms);
        c.update(state);
    }
    ASSERT_EQ(state.structures.size(), 1u);
    const BuiltStructure& s = *state.structures.active();
    EXPECT_EQ(s.kind, StructureKind::Kdtree);
    EXPECT_EQ(s.kd_params.empty_bonus, 0.5f);
    EXPECT_FALSE(state.has_bvh)
        << "has_bvh and stats mirror the active structure only when it is a BVH";
    EXPECT_EQ(state.stats.nodes, 0u);
    EXPECT_TRUE(state.log.contains("built kd-tree SAH #1"));

    // An invalid kd parameter builds nothing.
    state.kd_params.empty_bonus = 2.0f;
    state.build_requested = true;
    c.update(state);
    EXPECT_FALSE(state.build_running);
}

// Polls like the frame loop until no build runs, at time `now` (past any auto-rebuild delay).
void poll_until_idle(BuildController& c, ExplorerState& state,
                     BuildController::Clock::time_point now) {
    using namespace std::chrono_literals;
    const auto end = std::chrono::steady_clock::now() + 60s;
    do {
        std::this_thread::sleep_for(2ms);
        c.update(state, now);
    } while (state.build_running && std::chrono::steady_clock::now() < end);
}

TEST(StructureListKinds, AutoRebuildFollowsTheKindsParameters) {
    using namespace std::chrono_literals;
    const Scene scene = make_sphere(3000);
    ExplorerState state;
    state.kind = StructureKind::Kdtree;
    BuildController c(scene);
    c.build_now(state, next_build_params(state));
    state.auto_rebuild = true;
    const auto t0 = BuildController::Clock::now();
    c.update(state, t0);
    // A BVH parameter changed while a kd-tree is chosen rebuilds nothing.
    state.params.max_leaf = 7;
    c.update(state, t0 + 10ms);
    EXPECT_FALSE(state.rebuild_pending);
    // A kd parameter: the active kd-tree is rebuilt in place once the value settles.
    state.kd_params.empty_bonus = 0.6f;
    c.update(state, t0 + 20ms);
    EXPECT_TRUE(state.rebuild_pending);
    poll_until_idle(c, state, t0 + 20ms + BuildController::kAutoRebuildDelay);
    ASSERT_EQ(state.structures.size(), 1u);
    EXPECT_EQ(state.structures.active()->name, "kd-tree SAH #2");
    EXPECT_EQ(state.structures.active()->kd_params.empty_bonus, 0.6f);
    // Switching the kind rebuilds the active structure as a grid.
    state.kind = StructureKind::Grid;
    const auto t1 = t0 + 1s;
    c.update(state, t1);
    poll_until_idle(c, state, t1 + BuildController::kAutoRebuildDelay);
    ASSERT_EQ(state.structures.size(), 1u);
    EXPECT_EQ(state.structures.active()->name, "grid #3");
    EXPECT_TRUE(state.log.contains("built grid #3"));
}

TEST(KdNodeView, DecodesTheNodeAsCoreDoes) {
    const Scene scene = make_sphere(3000);
    const KdTree tree = build_kdtree(scene, KdBuildParams{});
    const KdIndex index = index_kd(tree);
    ASSERT_GT(tree.nodes.size(), 3u);
    bool saw_leaf = false, saw_inner = false;
    for (uint32_t n = 0; n < tree.nodes.size(); ++n) {
        const KdNodeView v = kd_node_view(tree, index, n, SahCost{}, 4);
        const std::vector<KdNodeField> expect = decode_kd_node(tree.nodes[n]);
        ASSERT_EQ(v.fields.size(), expect.size());
        for (size_t f = 0; f < expect.size(); ++f) {
            EXPECT_EQ(v.fields[f].name, expect[f].name);
            EXPECT_EQ(v.fields[f].raw, expect[f].raw);
            EXPECT_EQ(v.fields[f].bits, expect[f].bits);
            EXPECT_EQ(v.fields[f].meaning, expect[f].meaning);
        }
        EXPECT_EQ(encode_kd_node(v.fields), tree.nodes[n]);
        EXPECT_EQ(std::memcmp(v.bytes.data(), &tree.nodes[n], 8), 0);
        EXPECT_EQ(v.depth, index.depth[n]);
        if (tree.nodes[n].is_leaf()) {
            saw_leaf = true;
            EXPECT_EQ(v.left, kInvalidId);
            EXPECT_EQ(v.prims.size(), std::min<size_t>(4, tree.nodes[n].count()));
            for (size_t i = 0; i < v.prims.size(); ++i)
                EXPECT_EQ(v.prims[i], tree.prim_index[tree.nodes[n].offset() + i]);
        } else {
            saw_inner = true;
            EXPECT_EQ(v.left, n + 1);
            EXPECT_EQ(v.right, tree.nodes[n].right());
            EXPECT_EQ(index.parent[v.left], n);
            EXPECT_EQ(index.parent[v.right], n);
        }
    }
    EXPECT_TRUE(saw_leaf && saw_inner);
    EXPECT_EQ(kd_node_view(tree, index, uint32_t(tree.nodes.size()), SahCost{}, 4).node,
              kInvalidId);
}

TEST(GridCellView, ShowsTheCellsReferences) {
    const Scene scene = make_sphere(2000);
    const Grid grid = build_grid(scene, GridBuildParams{});
    for (uint32_t c = 0; c < grid.cell_count(); ++c) {
        if (grid.cell_ref_count(c) == 0) continue;
        const GridCellView v = grid_cell_view(grid, c, 1000);
        EXPECT_EQ(v.refs, grid.cell_ref_count(c));
        ASSERT_EQ(v.prims.size(), v.refs);
        for (uint32_t i = 0; i < v.refs; ++i)
            EXPECT_EQ(v.prims[i], grid.refs[grid.cell_start[c] + i]);
        EXPECT_EQ(grid.cell_index(v.xyz.x, v.xyz.y, v.xyz.z), c);
        break;
    }
}

}  // namespace
