#include "ui/insertion_parameters.h"

#include "ui/param_widgets.h"

namespace accelscope {

namespace {

constexpr InsertionMeasure kMeasures[] = {InsertionMeasure::Comb, InsertionMeasure::Sum,
                                          InsertionMeasure::Min, InsertionMeasure::Area,
                                          InsertionMeasure::Random};
constexpr InsertionOrder kOrders[] = {InsertionOrder::Input, InsertionOrder::Random,
                                      InsertionOrder::Morton};

}  // namespace

void draw_insertion_parameters(BvhBuildParams& p, InsertionParamsShown shown) {
    if (shown.from) {
        if (ImGui::BeginCombo("from", builder_name(p.insertion_from))) {
            for (const BuilderRow& b : bvh_builders())
                if (b.seeds_bhh13 && ImGui::Selectable(b.name, b.id == p.insertion_from))
                    p.insertion_from = b.id;
            ImGui::EndCombo();
        }
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("the builder of the tree the optimisation starts from");
    }
    if (shown.incremental) {
        enum_combo("order", p.incremental.order, kOrders, order_name);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("the order the primitives are inserted in");
        if (p.incremental.order == InsertionOrder::Random) {
            int seed = int(p.incremental.seed & 0x7fffffff);
            if (ImGui::InputInt("seed", &seed)) p.incremental.seed = uint64_t(std::max(seed, 0));
        }
        float growth = float(p.incremental.update_growth);
        if (ImGui::DragFloat("update growth", &growth, 0.05f, 0.0f,
                             float(IncrementalParams::kMaxGrowth), "%.2f",
                             ImGuiSliderFlags_AlwaysClamp))
            p.incremental.update_growth = growth;
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip(
                "a global update (BHH13 passes) whenever the inserted count grew by this factor "
                "(%.2f..%.0f); 0 = only at the end",
                IncrementalParams::kMinGrowth, IncrementalParams::kMaxGrowth);
        input_uint("update passes", p.incremental.update_passes, 0, InsertionOptParams::kMaxPasses,
                   "BHH13 passes of an intermediate global update");
    }
    if (shown.parallel) ImGui::Checkbox("parallel insertion", &p.incremental.parallel);
    enum_combo("measure", p.insertion.measure, kMeasures, measure_name);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("inefficiency measure that picks the nodes to re-insert");
    float batch = float(p.insertion.batch_fraction * 100.0);
    if (ImGui::DragFloat("batch %", &batch, 0.05f, 0.001f, 100.0f, "%.3f",
                         ImGuiSliderFlags_AlwaysClamp))
        p.insertion.batch_fraction = batch / 100.0;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("inner nodes re-inserted per pass, in percent");
    input_uint("max passes", p.insertion.max_passes, 0, InsertionOptParams::kMaxPasses,
               "pass budget");
    ImGui::Checkbox("reject worse updates", &p.insertion.reject_worse);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("roll back an update that does not lower the cost (off: plain BHH13)");
}

}  // namespace accelscope
