// The Structures panel's comparison table at the explorer's default size (1280 x 800, the default
// panel layout of ui/panels.cpp): with a BVH, a kd-tree and a grid listed, figures as wide as
// those of an 871k-triangle scene, every column fits the panel (no sideways scrolling), and the
// kind-specific columns appear only with their kind. Skips without EGL surfaceless.
#include <imgui_internal.h>

#include <string>
#include <vector>

#include "imgui_panel_test.h"
#include "ui/explorer_state.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"

using namespace accelscope;

namespace {

class StructuresTableTest : public test::ImguiPanelTest<1280, 800> {
  protected:
    void SetUp() override {
        ImguiPanelTest::SetUp();
        if (IsSkipped()) return;
        state_.panel_open.fill(false);
        state_.panel_open[kStructuresPanel] = true;
    }
    // Draws the panels a few frames (the table sizes its columns from the frame before).
    void draw() {
        for (int f = 0; f < 3; ++f) {
            imgui_->begin_frame(kW, kH, 1.0f / 60.0f);
            draw_panels(state_);
            imgui_->end_frame();
        }
    }
    // The table's own scrolling window inside the panel.
    static ImGuiWindow* table_window() {
        ImGuiWindow* panel = ImGui::FindWindowByName("Structures");
        if (!panel) return nullptr;
        for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows)
            if (w->ParentWindow == panel &&
                std::string(w->Name).find("structures") != std::string::npos)
                return w;
        return nullptr;
    }
    // The header labels of the table, in order.
    static std::vector<std::string> headers() {
        std::vector<std::string> out;
        ImGuiWindow* w = table_window();
        ImGuiTable* t = nullptr;
        for (ImGuiTable& table : ImGui::GetCurrentContext()->Tables.Buf)
            if (w && table.InnerWindow == w) t = &table;
        if (!t) return out;
        for (int c = 0; c < t->ColumnsCount; ++c) out.emplace_back(ImGui::TableGetColumnName(t, c));
        return out;
    }

    void add_bvh() {
        BuiltStructure s;
        s.kind = StructureKind::Bvh;
        s.params.builder = BvhBuilder::MedianSpatial;  // the longest builder name
        s.summary = {1742611, 871306, 33, 51.4305, 58'000'000, {}, {}, {}};
        s.summary.bvh = BvhStats{};
        s.seconds = 14.123;
        state_.structures.add(std::move(s));
    }
    void add_kd() {
        BuiltStructure s;
        s.kind = StructureKind::Kdtree;
        s.summary = {12345678, 6172839, 41, 61.252, 1'294'967'296, {}, KdStats{}, {}};
        s.summary.kd->duplicated_refs = 9876543;
        s.summary.kd->empty_leaves = 3456789;
        s.seconds = 123.456;
        state_.structures.add(std::move(s));
    }
    void add_grid() {
        BuiltStructure s;
        s.kind = StructureKind::Grid;
        s.summary = {3484224, 1234567, 0, 1234.567, 400'000'000, {}, {}, GridStats{}};
        s.summary.grid->res = glm::uvec3(181, 127, 152);  // lambda 4 on the 871k dragon
        s.seconds = 3.5;
        state_.structures.add(std::move(s));
    }

    ExplorerState state_;
};

TEST_F(StructuresTableTest, MixedKindsFitTheDefaultPanelWithoutScrolling) {
    for (int i = 0; i < 12; ++i) add_bvh();  // two-digit serials in the names
    for (int i = 0; i < 10; ++i) state_.structures.remove(0);
    add_kd();
    add_grid();
    draw();
    ImGuiWindow* w = table_window();
    ASSERT_NE(w, nullptr);
    EXPECT_EQ(w->ScrollMax.x, 0.0f) << "table content " << w->ContentSize.x << " px in a "
                                    << w->InnerRect.GetWidth() << " px panel";
    const std::vector<std::string> h = headers();
    ASSERT_EQ(h.size(), 11u);
    EXPECT_EQ(h[7], "dup refs");
    EXPECT_EQ(h[8], "empty");
    EXPECT_EQ(h[9], "grid res");
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(StructuresTableTest, KindColumnsOnlyWithTheirKind) {
    add_bvh();
    draw();
    EXPECT_EQ(headers().size(), 8u);
    add_grid();
    draw();
    std::vector<std::string> h = headers();
    ASSERT_EQ(h.size(), 9u);
    EXPECT_EQ(h[7], "grid res");
    state_.structures.remove(1);
    add_kd();
    draw();
    h = headers();
    ASSERT_EQ(h.size(), 10u);
    EXPECT_EQ(h[7], "dup refs");
    EXPECT_EQ(h[8], "empty");
}

}  // namespace
