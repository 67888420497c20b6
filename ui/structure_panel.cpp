// Structure panel: the structure kind (BVH, kd-tree, grid) and its parameters: for a BVH the
// builder (the four top-down ones, BHH13 insertion-opt, BHH15 incremental) and every
// BvhBuildParams field, for a kd-tree K_T, K_I, empty bonus, max depth, min leaf and ropes
// (ALGORITHMS.md section 3), for a grid lambda, max resolution and the overlap test (section 2);
// each limited to the range core validate() accepts. Then the Build button, the running build's
// progress bar and Cancel button, and the auto-rebuild option.
#include <algorithm>

#include "core/bvh/build/build_params.h"
#include "ui/imgui_include.h"
#include "ui/insertion_parameters.h"
#include "ui/panels.h"
#include "ui/param_widgets.h"

namespace accelscope {

namespace {

// K_T and K_I of the SAH (ALGORITHMS.md section 1).
void cost_parameters(SahCost& c) {
    ImGui::DragFloat("K_T", &c.kt, 0.01f, 0.0f, 1e6f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("SAH cost of one traversal step (0..1e6)");
    ImGui::DragFloat("K_I", &c.ki, 0.01f, 1e-6f, 1e6f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("SAH cost of one ray/triangle test (1e-6..1e6)");
}

void kd_parameters(KdBuildParams& p) {
    cost_parameters(p.cost);
    ImGui::DragFloat("empty bonus", &p.empty_bonus, 0.005f, 0.0f, 0.99f, "%.3f",
                     ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "a split with an empty side costs (1 - bonus) times its SAH cost (0..0.99)");
    input_uint("max depth", p.max_depth, 0, KdBuildParams::kMaxDepth,
               "deeper nodes become leaves; 0 = 8 + 1.3 log2 N");
    input_uint("min leaf", p.min_leaf, 1, KdBuildParams::kMaxMinLeaf,
               "nodes with this many primitives or fewer become leaves");
    ImGui::Checkbox("ropes", &p.ropes);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("six neighbour links per leaf, for the ropes traversal");
}

void grid_parameters(GridBuildParams& p) {
    ImGui::DragFloat("lambda", &p.lambda, 0.05f, 0.01f, GridBuildParams::kMaxLambda, "%.2f",
                     ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("density: about lambda * N cells (0.01..%.0f)",
                          GridBuildParams::kMaxLambda);
    input_uint("max resolution", p.max_resolution, 1, GridBuildParams::kMaxResolution,
               "cells per axis at most");
    ImGui::Checkbox("exact overlap", &p.exact_overlap);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "on: triangle/box SAT test per cell; off: every cell the triangle's bounding box "
            "overlaps");
    ImGui::Checkbox("parallel", &p.parallel);
}

void bvh_parameters(BvhBuildParams& p) {
    if (ImGui::BeginCombo("builder", builder_name(p.builder))) {
        for (const BuilderRow& b : bvh_builders())
            if (ImGui::Selectable(b.name, b.id == p.builder)) p.builder = b.id;
        ImGui::EndCombo();
    }
    cost_parameters(p.cost);
    input_uint("max leaf", p.max_leaf, 1, BvhBuildParams::kMaxLeafLimit,
               "most primitives per leaf");
    // Greyed out where the build ignores them (param_use: insertion-opt uses its initial
    // builder's).
    const BvhParamUse use = param_use(p);
    // min_leaf's upper end is max_leaf, as validate() requires.
    p.min_leaf = std::min(p.min_leaf, p.max_leaf);
    ImGui::BeginDisabled(!use.min_leaf);
    input_uint("min leaf", p.min_leaf, 1, p.max_leaf, "SAH builders do not split nodes this small");
    ImGui::EndDisabled();
    ImGui::BeginDisabled(!use.bins);
    input_uint("bins", p.bins, 2, BvhBuildParams::kMaxBins, "binned SAH: bins per axis");
    ImGui::EndDisabled();
    input_uint("max depth", p.max_depth, 1, BvhBuildParams::kMaxDepth,
               "deeper nodes become leaves");
    ImGui::BeginDisabled(!use.parallel);
    ImGui::Checkbox("parallel", &p.parallel);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(
            use.parallel ? "top-down build: oneTBB tasks for the top levels"
                         : "incremental trees: see \"parallel insertion\" in the parameters below");
    // Folded by default and on the checkbox's row, so the panel keeps its height and the Boxes
    // panel below stays clear of it. BHH15's parameters also where insertion-opt starts from an
    // incremental tree.
    const bool opt = p.builder == BvhBuilder::InsertionOpt;
    const bool incremental = p.builder == BvhBuilder::Incremental ||
                             (opt && p.insertion_from == BvhBuilder::Incremental);
    if (opt || p.builder == BvhBuilder::Incremental) {
        ImGui::SameLine(0.0f, 40.0f);
        if (ImGui::TreeNode(opt ? "BHH13 parameters" : "BHH15 parameters")) {
            draw_insertion_parameters(p, {opt, incremental, incremental});
            ImGui::TreePop();
        }
    }
}

const char* kind_title(StructureKind k) {
    switch (k) {
        case StructureKind::Bvh:
            return "BVH";
        case StructureKind::Kdtree:
            return "kd-tree";
        case StructureKind::Grid:
            return "uniform grid";
    }
    return "?";
}

}  // namespace

void draw_structure_panel(ExplorerState& state) {
    if (!ImGui::Begin("Structure")) {
        ImGui::End();
        return;
    }
    if (ImGui::BeginCombo("structure", kind_title(state.kind))) {
        for (StructureKind k : structure_kinds())
            if (ImGui::Selectable(kind_title(k), k == state.kind)) state.kind = k;
        ImGui::EndCombo();
    }
    switch (state.kind) {
        case StructureKind::Bvh:
            bvh_parameters(state.params);
            break;
        case StructureKind::Kdtree:
            kd_parameters(state.kd_params);
            break;
        case StructureKind::Grid:
            grid_parameters(state.grid_params);
            break;
    }

    const std::string err = validate(next_build_params(state));
    ImGui::BeginDisabled(!err.empty() || state.build_running);
    if (ImGui::Button("Build")) state.build_requested = true;
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("build a new structure next to the others, on a background job");
    ImGui::SameLine();
    ImGui::Checkbox("auto-rebuild", &state.auto_rebuild);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "a parameter change rebuilds the active structure (cancelling a running build)");
    if (!err.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", err.c_str());
    if (state.build_running) {
        ImGui::ProgressBar(state.build_progress, ImVec2(-70.0f, 0.0f));
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) state.cancel_requested = true;
    } else if (state.rebuild_pending) {
        ImGui::TextDisabled("rebuild when the parameters settle");
    }
    if (const BuiltStructure* active = state.structures.active())
        ImGui::TextDisabled("active: %s, %.3f s", active->name.c_str(), active->seconds);
    ImGui::End();
}

}  // namespace accelscope
