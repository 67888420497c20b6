// The Cost lab panel (issue 17; docs/algorithms.md section 1.1): the next build's parameters
// with auto-rebuild, the active structure's predicted (SAH, EPO, their mix) and measured cost
// side by side with the change since the previous measurement and a history, and sweeps of one
// or two parameters (of one kind or across kinds) plotted as they run (a line plot, or a heat
// table for two) with the best setting marked, the correlations and export; and the newest
// measurement's predicted against measured shares node by node (a scatter plot, the nodes the
// SAH misjudges most; a click selects the node).
#include <algorithm>
#include <cmath>

#include "core/accel/structure_kinds.h"
#include "core/text_format.h"
#include "ui/panels.h"
#include "ui/param_widgets.h"
#include "ui/plot.h"

namespace accelscope {

namespace {

constexpr ImU32 kMeasuredColor = IM_COL32(255, 170, 60, 255);
constexpr ImU32 kSahColor = IM_COL32(90, 170, 255, 255);
constexpr ImU32 kEpoColor = IM_COL32(140, 220, 120, 255);
constexpr ImU32 kGpuColor = IM_COL32(230, 110, 200, 255);
constexpr ImU32 kLeafColor = IM_COL32(255, 170, 60, 200);
constexpr ImU32 kInnerColor = IM_COL32(90, 170, 255, 200);
// A kind's colours across kinds: its measured line, its SAH line (lighter).
constexpr ImU32 kKindColor[] = {IM_COL32(255, 170, 60, 255), IM_COL32(90, 170, 255, 255),
                                IM_COL32(140, 220, 120, 255), IM_COL32(230, 110, 200, 255),
                                IM_COL32(240, 230, 100, 255)};
ImU32 lighter(ImU32 c) {
    const auto mix = [&](int shift) { return (((c >> shift) & 0xFF) + 255u) / 2u; };
    return IM_COL32(mix(IM_COL32_R_SHIFT), mix(IM_COL32_G_SHIFT), mix(IM_COL32_B_SHIFT), 200);
}

// A value and its change since the previous entry (lower is better for every row).
void value_row(const char* label, const char* unit, double v, const double* prev,
               const char* fmt = "%.3f") {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(label);
    ImGui::TableNextColumn();
    ImGui::Text(fmt, v);
    ImGui::SameLine();
    ImGui::TextDisabled("%s", unit);
    ImGui::TableNextColumn();
    if (prev && *prev != 0.0) {
        const double d = v - *prev, pct = 100.0 * d / std::abs(*prev);
        const ImVec4 c = std::abs(pct) < 0.5 ? ImVec4(0.7f, 0.7f, 0.7f, 1)
                         : d < 0.0           ? ImVec4(0.4f, 1.0f, 0.4f, 1)
                                             : ImVec4(1.0f, 0.45f, 0.4f, 1);
        ImGui::TextColored(c, "%+.3g (%+.1f%%)", d, pct);
    } else {
        ImGui::TextDisabled("-");
    }
}

void measure_section(CostLabState& s, const BuiltStructure* active, Commands& out) {
    if (ImGui::BeginCombo("rays", ray_distribution_name(s.rays))) {
        for (RayDistribution d : {RayDistribution::Primary, RayDistribution::Diffuse,
                                  RayDistribution::Shadow, RayDistribution::Random})
            if (ImGui::Selectable(ray_distribution_name(d), d == s.rays)) s.rays = d;
        ImGui::EndCombo();
    }
    tooltip(
        "primary: the view's camera; diffuse: one bounce from its hits; shadow: from its hits "
        "to a light under the scene's top; random: lines through the scene box");
    ImGui::SliderInt("batch", &s.batch_rays, CostLabState::kMinRays, CostLabState::kMaxRays,
                     "%d rays", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderInt("repeat", &s.repeat, 1, 10, "best of %d");
    tooltip("timed passes over the batch on one thread; the fastest counts");
    ImGui::DragFloat("eval K_T", &s.eval_kt, 0.01f, 0.0f, 100.0f, "%.2f");
    ImGui::DragFloat("eval K_I", &s.eval_ki, 0.01f, 1e-3f, 100.0f, "%.2f");
    tooltip(
        "the constants SAH and EPO are evaluated with for every entry, so entries built with "
        "other K_T / K_I compare as trees");
    ImGui::Checkbox("time on the GPU too", &s.gpu_time);
    tooltip(
        "trace the batch with the GPU kernel of the structure's traversal as well (the view "
        "pauses while it runs: the GPU context is the window's)");
    if (s.gpu_time) {
        ImGui::SameLine();
        int clock = int(s.rank_by);
        ImGui::SetNextItemWidth(90.0f);
        if (ImGui::Combo("sweeps rank by", &clock, "CPU time\0GPU time\0"))
            s.rank_by = SweepClock(clock);
    }
    ImGui::Checkbox("measure every new structure", &s.auto_measure);
    ImGui::SameLine();
    ImGui::BeginDisabled(!active || s.measuring);
    if (ImGui::Button("Measure")) out.push(CommandKind::CostLabMeasure);
    ImGui::EndDisabled();
    if (s.measuring) ImGui::ProgressBar(float(s.measure_progress), ImVec2(-1, 0), "measuring");
    if (!s.error.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", s.error.c_str());
    if (s.history.empty()) {
        ImGui::TextDisabled("no measurement yet");
        return;
    }
    const CostLabEntry& e = s.history.back();
    const CostLabEntry* p = s.history.size() > 1 ? &s.history[s.history.size() - 2] : nullptr;
    ImGui::Text("%s, %s", e.structure.c_str(), e.traversal.c_str());
    ImGui::TextDisabled("%zu %s rays; change since %s", e.measured.rays,
                        ray_distribution_name(s.rays), p ? p->structure.c_str() : "-");
    ImGui::SliderFloat("w (EPO weight)", &s.epo_weight, 0.0f, 1.0f, "%.2f");
    if (!ImGui::BeginTable("now", 3, ImGuiTableFlags_SizingStretchProp)) return;
    const double ps = p ? p->sah : 0.0, pe = p && p->epo ? *p->epo : 0.0;
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("predicted");
    value_row("SAH", "", e.sah, p ? &ps : nullptr);
    if (e.epo) {
        value_row("EPO", "", *e.epo, p && p->epo ? &pe : nullptr);
        const double w = s.epo_weight, mix = (1 - w) * e.sah + w * *e.epo,
                     pmix = (1 - w) * ps + w * pe;
        value_row("(1-w) SAH + w EPO", "", mix, p && p->epo ? &pmix : nullptr);
    }
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("measured");
    const MeasuredCost& m = e.measured;
    const MeasuredCost* pm = p ? &p->measured : nullptr;
    const double pns = pm ? pm->ns_per_ray() : 0, pbox = pm ? pm->box_tests : 0,
                 pprim = pm ? pm->prim_tests : 0, psteps = pm ? pm->steps : 0,
                 pleaf = pm ? pm->leaf_stddev : 0;
    value_row("time", "ns/ray", m.ns_per_ray(), pm ? &pns : nullptr, "%.1f");
    if (e.gpu_ns_per_ray) {
        const double pg = p && p->gpu_ns_per_ray ? *p->gpu_ns_per_ray : 0.0;
        value_row("GPU time", "ns/ray", *e.gpu_ns_per_ray, pg > 0.0 ? &pg : nullptr, "%.1f");
    }
    value_row("box tests", "/ray", m.box_tests, pm ? &pbox : nullptr, "%.2f");
    value_row("triangle tests", "/ray", m.prim_tests, pm ? &pprim : nullptr, "%.2f");
    value_row("steps", "/ray", m.steps, pm ? &psteps : nullptr, "%.2f");
    value_row("LCV", "leaves", m.leaf_stddev, pm ? &pleaf : nullptr, "%.2f");
    ImGui::EndTable();
    if (!e.gpu_error.empty())
        ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "GPU: %s", e.gpu_error.c_str());
    if (ImGui::TreeNode("history")) {
        if (ImGui::BeginTable("history", 5,
                              ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
            for (const char* h : {"structure", "SAH", "EPO", "ns/ray", "settings"})
                ImGui::TableSetupColumn(h);
            ImGui::TableHeadersRow();
            for (auto it = s.history.rbegin(); it != s.history.rend(); ++it) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(it->structure.c_str());
                ImGui::TableNextColumn();
                ImGui::Text("%.3f", it->sah);
                ImGui::TableNextColumn();
                if (it->epo)
                    ImGui::Text("%.3f", *it->epo);
                else
                    ImGui::TextDisabled("-");
                ImGui::TableNextColumn();
                ImGui::Text("%.1f", it->measured.ns_per_ray());
                ImGui::TableNextColumn();
                ImGui::TextDisabled("%s", it->settings.c_str());
            }
            ImGui::EndTable();
        }
        ImGui::TreePop();
    }
}

void axis_widgets(CostLabSweepAxis& a, const std::vector<std::string>& names, bool optional,
                  int id) {
    ImGui::PushID(id);
    const char* shown = a.name.empty() ? "(none)" : a.name.c_str();
    if (ImGui::BeginCombo(id == 0 ? "parameter" : "second", shown)) {
        if (optional && ImGui::Selectable("(none)", a.name.empty())) a.name.clear();
        for (const std::string& n : names)
            if (ImGui::Selectable(n.c_str(), n == a.name)) a.name = n;
        ImGui::EndCombo();
    }
    if (!a.name.empty()) {
        double range[2] = {a.lo, a.hi};
        if (ImGui::InputScalarN("from / to", ImGuiDataType_Double, range, 2)) {
            a.lo = range[0];
            a.hi = range[1];
        }
        ImGui::SliderInt("steps", &a.steps, 1, 64);
        ImGui::SameLine();
        ImGui::Checkbox("log", &a.log);
    }
    ImGui::PopID();
}

// The valid settings' point index of setting `i` (invalid settings are not plotted).
size_t plotted_index(const SweepResult& r, size_t i) {
    size_t k = 0;
    for (size_t j = 0; j < i; ++j) k += r.settings[j].error.empty();
    return k;
}

// One axis: per kind its measured time (and GPU time) on the left axis and SAH and EPO on the
// right; the best setting over all kinds ringed. Kinds without an axis are listed below.
void sweep_line_plot(const CostLabState& s) {
    const SweepAcrossResult& r = s.sweep;
    const bool across = r.parts.size() > 1;
    std::vector<PlotSeries> series;
    std::optional<std::pair<size_t, size_t>> marked;
    std::string axis_name;
    for (size_t p = 0; p < r.parts.size() && p < s.sweep_requests.size(); ++p) {
        const SweepRequest& rq = s.sweep_requests[p];
        if (rq.axes.empty()) continue;
        axis_name = rq.axes[0].name;
        const std::string kind = across ? std::string(structure_name(rq.base.kind)) + " " : "";
        const ImU32 c = across ? kKindColor[p % std::size(kKindColor)] : kMeasuredColor;
        PlotSeries measured, gpu, sah, epo;
        measured.name = kind + "measured";
        measured.color = c;
        gpu.name = kind + "GPU";
        gpu.color = across ? lighter(kGpuColor) : kGpuColor;
        sah.name = kind + "SAH";
        sah.color = across ? lighter(c) : kSahColor;
        epo.name = kind + "EPO";
        epo.color = kEpoColor;
        sah.right = epo.right = true;
        for (const SweepSetting& st : r.parts[p].settings) {
            if (!st.error.empty()) continue;
            const double x = st.values[0];
            measured.x.push_back(x);
            measured.y.push_back(st.measured.ns_per_ray());
            gpu.x.push_back(x);
            gpu.y.push_back(st.gpu_ns_per_ray().value_or(NAN));
            sah.x.push_back(x);
            sah.y.push_back(st.sah_cost);
            epo.x.push_back(x);
            epo.y.push_back(st.epo.value_or(NAN));
        }
        const bool ranked_gpu = r.parts[p].ranked_by == SweepClock::Gpu;
        if (r.best && r.best->first == p)
            marked = {{series.size() + (ranked_gpu && !across ? 1 : 0),
                       plotted_index(r.parts[p], r.best->second)}};  // the ranked series
        // Across kinds only the ranked time and SAH of each kind (a legend line each).
        const bool has_gpu =
            std::any_of(gpu.y.begin(), gpu.y.end(), [](double v) { return v > 0; });
        if (!across || !ranked_gpu) series.push_back(measured);
        if (ranked_gpu || (has_gpu && !across)) series.push_back(gpu);
        series.push_back(sah);
        if (!across &&
            std::any_of(epo.y.begin(), epo.y.end(), [](double v) { return std::isfinite(v); }))
            series.push_back(epo);
    }
    PlotOptions o;
    o.x = {axis_name, s.axis[0].log};
    o.y = {"ns per ray", s.plot_log_y};
    o.y_right = {"cost", s.plot_log_y};
    o.marked = marked;
    if (across) o.height += 16.0f * float(series.size());  // the legend's lines above the frame
    draw_line_plot("sweep", series, o);
    for (size_t p = 0; p < r.parts.size() && p < s.sweep_requests.size(); ++p)
        if (s.sweep_requests[p].axes.empty() && !r.parts[p].settings.empty()) {
            const SweepSetting& d = r.parts[p].settings[0];
            ImGui::TextDisabled("%s (its defaults: no %s): %.1f ns/ray, SAH %.3f",
                                structure_name(s.sweep_requests[p].base.kind), axis_name.c_str(),
                                d.measured.ns_per_ray(), d.sah_cost);
        }
}

// Two axes: a heat table of the ranked time per kind.
void sweep_heat_tables(const CostLabState& s) {
    const SweepAcrossResult& r = s.sweep;
    for (size_t p = 0; p < r.parts.size() && p < s.sweep_requests.size(); ++p) {
        const SweepRequest& rq = s.sweep_requests[p];
        const SweepResult& part = r.parts[p];
        if (rq.axes.size() != 2) continue;
        if (r.parts.size() > 1) ImGui::TextUnformatted(structure_name(rq.base.kind));
        const std::vector<double>& rows = rq.axes[0].values;
        const std::vector<double>& cols = rq.axes[1].values;
        std::vector<std::vector<double>> v(rows.size(), std::vector<double>(cols.size(), NAN));
        std::optional<std::pair<size_t, size_t>> marked;
        for (size_t i = 0; i < part.settings.size(); ++i) {
            const size_t ri = i / cols.size(), ci = i % cols.size();
            if (ri < rows.size())
                v[ri][ci] = setting_ns_per_ray(part.settings[i], part.ranked_by).value_or(NAN);
            if (part.best && *part.best == i) marked = {{ri, ci}};
        }
        ImGui::PushID(int(p));
        draw_heat_table("sweep", rq.axes[0].name, rows, rq.axes[1].name, cols, v,
                        part.ranked_by == SweepClock::Gpu ? "GPU ns/ray" : "ns/ray", marked);
        ImGui::PopID();
    }
}

// "0.933", or "-" where a side is constant or missing.
std::string corr_text(const std::optional<double>& x) { return x ? format_text("%.3f", *x) : "-"; }

void correlation_lines(const char* label, const SweepCorrelations& c) {
    ImGui::Text("%s SAH %s / %s   EPO %s / %s", label, corr_text(c.sah.pearson).c_str(),
                corr_text(c.sah.spearman).c_str(), corr_text(c.epo.pearson).c_str(),
                corr_text(c.epo.spearman).c_str());
    if (c.combined.pearson)
        ImGui::Text("%s (1-w) SAH + w EPO, best w = %.2f: %s / %s", label, c.combined_w,
                    corr_text(c.combined.pearson).c_str(), corr_text(c.combined.spearman).c_str());
}

void kinds_widgets(CostLabState& s) {
    ImGui::Checkbox("across kinds", &s.across_kinds);
    tooltip(
        "sweep several kinds in one run: each is built with its Structure panel settings and "
        "the swept parameters it uses (a kind with none: its defaults), all in one plot");
    if (!s.across_kinds) return;
    for (StructureKind k : structure_kinds()) {
        bool on = std::find(s.kinds.begin(), s.kinds.end(), k) != s.kinds.end();
        ImGui::SameLine();
        if (ImGui::Checkbox(structure_name(k), &on)) {
            if (on)
                s.kinds.push_back(k);
            else
                s.kinds.erase(std::find(s.kinds.begin(), s.kinds.end(), k));
        }
    }
}

void sweep_section(CostLabState& s, const BuildSettings& build, Commands& out) {
    kinds_widgets(s);
    std::vector<std::string> names;
    if (s.across_kinds) {
        for (StructureKind k : s.kinds) {
            AccelBuildParams p = build.next;
            p.kind = k;
            for (const std::string& n : sweep_params_used(p))
                if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
        }
        ImGui::TextDisabled("a parameter goes to every chosen kind that uses it");
    } else {
        names = sweep_params_used(build.next);
        ImGui::TextDisabled("over the next build's settings (%s)", structure_name(build.next.kind));
    }
    axis_widgets(s.axis[0], names, false, 0);
    axis_widgets(s.axis[1], names, true, 1);
    if (s.sweep_running) {
        ImGui::ProgressBar(float(s.sweep_progress), ImVec2(-80, 0), "sweeping");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) out.push(CommandKind::CostLabCancelSweep);
    } else if (ImGui::Button("Run sweep")) {
        out.push(CommandKind::CostLabSweep);
    }
    tooltip(
        "each setting is built, its SAH and EPO evaluated and the batch traced, in the "
        "background; the plot fills in as settings finish");
    if (!s.sweep_error.empty())
        ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", s.sweep_error.c_str());
    const SweepAcrossResult& r = s.sweep;
    size_t settings = 0;
    for (const SweepResult& p : r.parts) settings += p.settings.size();
    if (s.sweep_requests.empty() || settings == 0 || r.parts.size() > s.sweep_requests.size())
        return;
    const bool two = std::any_of(s.sweep_requests.begin(), s.sweep_requests.end(),
                                 [](const SweepRequest& rq) { return rq.axes.size() == 2; });
    if (!two) {
        ImGui::Checkbox("log y", &s.plot_log_y);
        tooltip("both y axes on a log scale (the x axis follows the sweep's log setting)");
        sweep_line_plot(s);
    } else {
        sweep_heat_tables(s);
    }
    if (r.best) {
        const auto [p, i] = *r.best;
        const SweepRequest& rq = s.sweep_requests[p];
        const SweepSetting& b = r.parts[p].settings[i];
        std::string where =
            r.parts.size() > 1 ? std::string(structure_name(rq.base.kind)) + ": " : "";
        for (size_t a = 0; a < rq.axes.size(); ++a)
            where += rq.axes[a].name + " = " + format_text("%g", b.values[a]) + "  ";
        const bool gpu = r.parts[p].ranked_by == SweepClock::Gpu;
        ImGui::Text("best: %s%.1f ns/ray%s", where.c_str(),
                    setting_ns_per_ray(b, r.parts[p].ranked_by).value_or(0.0),
                    gpu ? " on the GPU" : "");
        const std::optional<double> def =
            setting_ns_per_ray(r.parts[p].defaults, r.parts[p].ranked_by);
        if (def && *def > 0.0)
            ImGui::TextDisabled("defaults %.1f ns/ray: %.3fx", *def,
                                *def / setting_ns_per_ray(b, r.parts[p].ranked_by).value_or(*def));
    }
    ImGui::TextDisabled("correlation with ns/ray (pearson / spearman)");
    for (size_t p = 0; p < r.parts.size(); ++p) {
        const std::string label =
            r.parts.size() > 1 ? std::string(structure_name(s.sweep_requests[p].base.kind)) + ":"
                               : "";
        correlation_lines(label.c_str(), r.parts[p].cpu);
        if (r.parts[p].gpu.sah.pearson) correlation_lines((label + " GPU").c_str(), r.parts[p].gpu);
    }
    if (r.parts.size() > 1) correlation_lines("all kinds:", r.pooled_cpu);
    char base[256];
    std::snprintf(base, sizeof base, "%s", s.export_base.c_str());
    if (ImGui::InputText("export to", base, sizeof base)) s.export_base = base;
    ImGui::SameLine();
    ImGui::BeginDisabled(s.sweep_running);
    if (ImGui::Button("Export")) out.push(CommandKind::CostLabExport);
    ImGui::EndDisabled();
    tooltip("writes BASE.json (every setting, the best, the correlations) and BASE.csv");
    if (!s.export_message.empty()) ImGui::TextDisabled("%s", s.export_message.c_str());
}

// The newest measurement node by node: predicted ((1 - w) SAH + w EPO) against measured share.
void node_shares_section(CostLabState& s, Commands& out) {
    if (s.history.empty() || s.history.back().shares.nodes.empty()) {
        ImGui::TextDisabled("measure a structure first");
        return;
    }
    const NodeShares& n = s.history.back().shares;
    if (n.has_epo) {
        ImGui::Checkbox("mix in EPO (w above)", &s.nodes_mix_epo);
        tooltip("predict each node's share by (1 - w) SAH + w EPO instead of SAH alone");
    }
    const double w = n.has_epo && s.nodes_mix_epo ? double(s.epo_weight) : 0.0;
    const auto predicted = [&](const NodeShare& x) { return (1.0 - w) * x.sah + w * x.epo; };
    ImGui::TextWrapped(
        "%zu nodes. Per ray: measured cost %.3f (sum of C_n x visits / rays), SAH %.3f. Share "
        "correlation over the nodes (pearson / spearman): SAH %s / %s, EPO %s / %s",
        n.nodes.size(), n.measured_cost, n.predicted_cost, corr_text(n.sah_pearson).c_str(),
        corr_text(n.sah_spearman).c_str(), corr_text(n.epo_pearson).c_str(),
        corr_text(n.epo_spearman).c_str());
    ImGui::SliderInt("points", &s.node_points, 100, 20000, "%d nodes",
                     ImGuiSliderFlags_Logarithmic);
    tooltip("the nodes of the largest predicted or measured share are drawn");
    const std::vector<size_t> top = top_node_shares(n, size_t(s.node_points));
    PlotSeries inner, leaf;
    inner.name = "inner";
    inner.color = kInnerColor;
    leaf.name = "leaf";
    leaf.color = kLeafColor;
    inner.lines = leaf.lines = false;
    inner.tag_name = leaf.tag_name = "node";
    for (size_t i : top) {
        const NodeShare& x = n.nodes[i];
        PlotSeries& ser = x.leaf ? leaf : inner;
        ser.x.push_back(predicted(x));
        ser.y.push_back(x.measured);
        ser.tags.push_back(x.id);
    }
    PlotOptions o;
    o.x = {w > 0.0 ? format_text("predicted share ((1-w) SAH + w EPO, w = %.2f)", w)
                   : "predicted share (SAH)",
           true};
    o.y = {"measured share", true};
    o.diagonal = true;
    o.height = 260.0f;
    const PlotSeries both[] = {inner, leaf};
    if (const PlotPick pick = draw_line_plot("node shares", both, o))
        out.push(CommandKind::SelectNode, both[pick->first].tags[pick->second]);
    ImGui::TextDisabled(
        "on the line: as predicted; above: the rays came more often (click: select)");
    // The nodes the prediction misses most (measured over predicted), among those that matter.
    std::vector<size_t> judged;
    for (size_t i : top)
        if (n.nodes[i].measured >= 1e-3 || predicted(n.nodes[i]) >= 1e-3) judged.push_back(i);
    const auto ratio = [&](size_t i) {
        return (n.nodes[i].measured + 1e-12) / (predicted(n.nodes[i]) + 1e-12);
    };
    std::sort(judged.begin(), judged.end(),
              [&](size_t a, size_t b) { return ratio(a) > ratio(b); });
    if (judged.empty() ||
        !ImGui::BeginTable("misjudged", 5,
                           ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit))
        return;
    for (const char* h : {"node", "", "predicted", "measured", "measured / predicted"})
        ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    const size_t k = std::min<size_t>(5, judged.size());
    std::vector<size_t> rows(judged.begin(), judged.begin() + ptrdiff_t(k));
    for (size_t j = judged.size() > k ? std::max(judged.size() - k, k) : judged.size();
         j < judged.size(); ++j)
        rows.push_back(judged[j]);
    for (size_t i : rows) {
        const NodeShare& x = n.nodes[i];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        if (ImGui::Selectable(std::to_string(x.id).c_str(), false,
                              ImGuiSelectableFlags_SpanAllColumns))
            out.push(CommandKind::SelectNode, x.id);
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", x.leaf ? "leaf" : "inner");
        ImGui::TableNextColumn();
        ImGui::Text("%.3f%%", 100.0 * predicted(x));
        ImGui::TableNextColumn();
        ImGui::Text("%.3f%%", 100.0 * x.measured);
        ImGui::TableNextColumn();
        ImGui::Text("%.2fx", ratio(i));
    }
    ImGui::EndTable();
}

}  // namespace

void draw_cost_lab_panel(CostLabState& s, BuildSettings& build, const BuiltStructure* active,
                         Commands& out) {
    if (ImGui::CollapsingHeader("parameters (next build)")) {
        const StructureAdapter& adapter = adapter_of(build.next.kind);
        param_sections_widgets(adapter.param_sections(), adapter.settings(build.next));
        if (ImGui::Button("Build")) out.push(CommandKind::Build);
        ImGui::SameLine();
        ImGui::Checkbox("auto-rebuild", &build.auto_rebuild);
        tooltip("a change rebuilds the active structure, and the lab measures the new one");
    }
    if (ImGui::CollapsingHeader("predicted and measured", ImGuiTreeNodeFlags_DefaultOpen))
        measure_section(s, active, out);
    ImGui::SetNextItemOpen(s.nodes_open, ImGuiCond_Once);
    if (ImGui::CollapsingHeader("nodes: predicted and measured shares"))
        node_shares_section(s, out);
    if (ImGui::CollapsingHeader("sweep", ImGuiTreeNodeFlags_DefaultOpen))
        sweep_section(s, build, out);
}

}  // namespace accelscope
