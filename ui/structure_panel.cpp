// Structure panel: the builder (the four top-down ones, BHH13 insertion-opt, BHH15 incremental)
// and every BvhBuildParams field, each limited to the range core
// validate() accepts, the Build button, the running build's progress bar and Cancel button, and
// the auto-rebuild option.
#include "core/bvh/build_params.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"

#include <algorithm>

namespace accelscope {

namespace {

constexpr BvhBuilder kBuilders[] = {BvhBuilder::MedianSpatial, BvhBuilder::MedianObject, BvhBuilder::SweepSah,
                                    BvhBuilder::BinnedSah,     BvhBuilder::InsertionOpt, BvhBuilder::Incremental};
constexpr InsertionMeasure kMeasures[] = {InsertionMeasure::Comb, InsertionMeasure::Sum, InsertionMeasure::Min,
                                          InsertionMeasure::Area, InsertionMeasure::Random};
constexpr InsertionOrder kOrders[] = {InsertionOrder::Input, InsertionOrder::Random, InsertionOrder::Morton};

// An unsigned field edited as an int, clamped to [lo, hi] (InputInt itself does not clamp).
void input_uint(const char* label, uint32_t& value, uint32_t lo, uint32_t hi, const char* help) {
    int v = int(value);
    if (ImGui::InputInt(label, &v)) value = uint32_t(std::clamp<int64_t>(v, lo, hi));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%u..%u)", help, lo, hi);
}

template <class T, size_t N, class Name>
void enum_combo(const char* label, T& value, const T (&options)[N], Name&& name) {
    if (ImGui::BeginCombo(label, name(value))) {
        for (T o : options)
            if (ImGui::Selectable(name(o), o == value)) value = o;
        ImGui::EndCombo();
    }
}

// The BHH13 / BHH15 parameters (ALGORITHMS.md sections 5 and 6) of the two insertion builders.
void insertion_parameters(BvhBuildParams& p) {
    if (p.builder == BvhBuilder::InsertionOpt) {
        if (ImGui::BeginCombo("from", builder_name(p.insertion_from))) {
            for (BvhBuilder b : kBuilders)
                if (b != BvhBuilder::InsertionOpt && ImGui::Selectable(builder_name(b), b == p.insertion_from))
                    p.insertion_from = b;
            ImGui::EndCombo();
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("the builder of the tree the optimisation starts from");
    }
    if (p.builder == BvhBuilder::Incremental) {
        enum_combo("order", p.incremental.order, kOrders, order_name);
        float growth = float(p.incremental.update_growth);
        if (ImGui::DragFloat("update growth", &growth, 0.05f, 0.0f, float(IncrementalParams::kMaxGrowth), "%.2f",
                             ImGuiSliderFlags_AlwaysClamp))
            p.incremental.update_growth = growth;
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("a global update (BHH13 passes) whenever the inserted count grew by this factor; "
                              "0 = only at the end");
        ImGui::Checkbox("parallel insertion", &p.incremental.parallel);
    }
    enum_combo("measure", p.insertion.measure, kMeasures, measure_name);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("inefficiency measure that picks the nodes to re-insert");
    float batch = float(p.insertion.batch_fraction * 100.0);
    if (ImGui::DragFloat("batch %", &batch, 0.05f, 0.001f, 100.0f, "%.3f", ImGuiSliderFlags_AlwaysClamp))
        p.insertion.batch_fraction = batch / 100.0;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("inner nodes re-inserted per pass, in percent");
    input_uint("max passes", p.insertion.max_passes, 0, InsertionOptParams::kMaxPasses, "pass budget");
}


}  // namespace

void draw_structure_panel(ExplorerState& state) {
    if (!ImGui::Begin("Structure")) {
        ImGui::End();
        return;
    }
    BvhBuildParams& p = state.params;
    if (ImGui::BeginCombo("builder", builder_name(p.builder))) {
        for (BvhBuilder b : kBuilders)
            if (ImGui::Selectable(builder_name(b), b == p.builder)) p.builder = b;
        ImGui::EndCombo();
    }
    ImGui::DragFloat("K_T", &p.cost.kt, 0.01f, 0.0f, 1e6f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("SAH cost of one traversal step (0..1e6)");
    ImGui::DragFloat("K_I", &p.cost.ki, 0.01f, 1e-6f, 1e6f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("SAH cost of one ray/triangle test (1e-6..1e6)");
    input_uint("max leaf", p.max_leaf, 1, BvhBuildParams::kMaxLeafLimit, "most primitives per leaf");
    // min_leaf's upper end is max_leaf, as validate() requires.
    p.min_leaf = std::min(p.min_leaf, p.max_leaf);
    input_uint("min leaf", p.min_leaf, 1, p.max_leaf, "SAH builders do not split nodes this small");
    const bool binned = p.builder == BvhBuilder::BinnedSah;
    ImGui::BeginDisabled(!binned);  // the other builders ignore the bin count
    input_uint("bins", p.bins, 2, BvhBuildParams::kMaxBins, "binned SAH: bins per axis");
    ImGui::EndDisabled();
    input_uint("max depth", p.max_depth, 1, BvhBuildParams::kMaxDepth, "deeper nodes become leaves");
    ImGui::Checkbox("parallel", &p.parallel);
    // Folded by default, so the panel keeps its height and the Boxes panel below stays clear of it.
    if ((p.builder == BvhBuilder::InsertionOpt || p.builder == BvhBuilder::Incremental) &&
        ImGui::TreeNode(p.builder == BvhBuilder::InsertionOpt ? "BHH13 parameters" : "BHH15 parameters")) {
        insertion_parameters(p);
        ImGui::TreePop();
    }

    const std::string err = validate(p);
    ImGui::BeginDisabled(!err.empty() || state.build_running);
    if (ImGui::Button("Build")) state.build_requested = true;
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("build a new structure next to the others, on a background job");
    ImGui::SameLine();
    ImGui::Checkbox("auto-rebuild", &state.auto_rebuild);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("a parameter change rebuilds the active structure (cancelling a running build)");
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
