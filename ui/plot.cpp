#include "ui/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/render/color_map.h"

namespace accelscope {

namespace {

constexpr ImU32 kAxisColor = IM_COL32(160, 160, 170, 255);
constexpr ImU32 kGridColor = IM_COL32(55, 55, 65, 255);
constexpr ImU32 kTextColor = IM_COL32(210, 210, 215, 255);

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

// The range of the values, widened a little (or to one decade) so points are not on the frame.
std::pair<double, double> range_of(const std::vector<double>& v, bool log) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double x : v)
        if (usable(x, log)) lo = std::min(lo, x), hi = std::max(hi, x);
    if (!(lo <= hi)) return {log ? 1.0 : 0.0, log ? 10.0 : 1.0};
    if (log) {
        lo = std::log10(lo), hi = std::log10(hi);
        if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
        const double pad = 0.05 * (hi - lo);
        return {lo - pad, hi + pad};  // in log10
    }
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
        const double d = std::max(std::abs(hi) * 0.1, 1e-9);
        lo -= d, hi += d;
    }
    const double pad = 0.06 * (hi - lo);
    return {lo - pad, hi + pad};
}

std::string tick_label(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", std::abs(v) < 1e-12 ? 0.0 : v);
    return b;
}

}  // namespace

std::vector<double> plot_ticks(double lo, double hi, bool log) {
    std::vector<double> t;
    if (!(lo < hi)) return t;
    if (log) {  // lo, hi are log10 values
        for (double e = std::ceil(lo); e <= hi + 1e-9; e += 1.0) t.push_back(std::pow(10.0, e));
        if (t.size() < 2)  // less than a decade: 1-2-5 steps inside it
            for (double v : plot_ticks(std::pow(10.0, lo), std::pow(10.0, hi), false))
                if (v > 0.0) t.push_back(v);
        std::sort(t.begin(), t.end());
        t.erase(std::unique(t.begin(), t.end()), t.end());
        return t;
    }
    // The smallest 1-2-5 step that leaves at most 6 intervals.
    const double mag = std::pow(10.0, std::floor(std::log10((hi - lo) / 6.0)));
    double step = 10.0 * mag;
    for (double m : {1.0, 2.0, 5.0})
        if ((hi - lo) / (m * mag) <= 6.0) {
            step = m * mag;
            break;
        }
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) t.push_back(v);
    return t;
}

PlotPick draw_line_plot(const char* id, std::span<const PlotSeries> series, const PlotOptions& o) {
    ImGui::PushID(id);
    const float width = std::max(160.0f, ImGui::GetContentRegionAvail().x);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("plot", ImVec2(width, o.height));
    const bool hovered = ImGui::IsItemHovered();
    const bool clicked = ImGui::IsItemClicked();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const bool has_right =
        std::any_of(series.begin(), series.end(), [](const PlotSeries& s) { return s.right; });
    const float line = ImGui::GetTextLineHeight();
    const float left = 52.0f, right = has_right ? 52.0f : 10.0f, bottom = 2.0f * line + 8.0f;
    // The legend above the frame, wrapped to its width: each series with its axis' title.
    std::vector<std::string> legend;
    std::vector<ImVec2> legend_at;
    float lx = origin.x + left, ly = origin.y + 2.0f;
    for (const PlotSeries& s : series) {
        const PlotAxis& axis = s.right ? o.y_right : o.y;
        legend.push_back(s.name + " (" + axis.title + (axis.log ? ", log" : "") +
                         (has_right ? (s.right ? ", right" : ", left") : "") + ")");
        const float w = 24.0f + ImGui::CalcTextSize(legend.back().c_str()).x;
        if (lx + w > origin.x + width - right && lx > origin.x + left) {
            lx = origin.x + left;
            ly += line + 2.0f;
        }
        legend_at.emplace_back(lx, ly);
        lx += w;
    }
    const float top = ly - origin.y + line + 6.0f;
    const ImVec2 p0(origin.x + left, origin.y + top),
        p1(origin.x + width - right, origin.y + o.height - bottom);
    dl->AddRectFilled(p0, p1, IM_COL32(22, 22, 28, 255));

    std::vector<double> xs, yl, yr;
    for (const PlotSeries& s : series) {
        xs.insert(xs.end(), s.x.begin(), s.x.end());
        (s.right ? yr : yl).insert((s.right ? yr : yl).end(), s.y.begin(), s.y.end());
    }
    const auto [x0, x1] = range_of(xs, o.x.log);
    const auto [l0, l1] = range_of(yl, o.y.log);
    const auto [r0, r1] = range_of(yr, o.y_right.log);
    const auto fx = [&, x0 = x0, x1 = x1](double v) {
        const double u = o.x.log ? std::log10(v) : v;
        return float(p0.x + (u - x0) / (x1 - x0) * (p1.x - p0.x));
    };
    const auto fy = [&](double v, bool r) {
        const bool lg = r ? o.y_right.log : o.y.log;
        const double a = r ? r0 : l0, b = r ? r1 : l1;
        const double u = lg ? std::log10(v) : v;
        return float(p1.y - (u - a) / (b - a) * (p1.y - p0.y));
    };
    // Grid, ticks and labels.
    for (double t : plot_ticks(x0, x1, o.x.log)) {
        const float x = fx(t);
        if (x < p0.x - 0.5f || x > p1.x + 0.5f) continue;
        dl->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), kGridColor);
        const std::string s = tick_label(t);
        const float w = ImGui::CalcTextSize(s.c_str()).x;
        dl->AddText(ImVec2(x - 0.5f * w, p1.y + 2.0f), kTextColor, s.c_str());
    }
    const auto y_ticks = [&](bool r) {
        const PlotAxis& axis = r ? o.y_right : o.y;
        for (double t : plot_ticks(r ? r0 : l0, r ? r1 : l1, axis.log)) {
            const float y = fy(t, r);
            if (y < p0.y - 0.5f || y > p1.y + 0.5f) continue;
            if (!r) dl->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), kGridColor);
            const std::string s = tick_label(t);
            const float w = ImGui::CalcTextSize(s.c_str()).x;
            dl->AddText(ImVec2(r ? p1.x + 4.0f : p0.x - w - 4.0f, y - 0.5f * line), kTextColor,
                        s.c_str());
        }
    };
    y_ticks(false);
    if (has_right) y_ticks(true);
    dl->AddRect(p0, p1, kAxisColor);
    const std::string xt = o.x.title + (o.x.log ? " (log)" : "");
    dl->AddText(
        ImVec2(0.5f * (p0.x + p1.x) - 0.5f * ImGui::CalcTextSize(xt.c_str()).x, p1.y + line + 4.0f),
        kTextColor, xt.c_str());
    // The y titles go into the legend line, beside their series (no rotated text in ImGui).
    // Series.
    for (size_t si = 0; si < series.size(); ++si) {
        const PlotSeries& s = series[si];
        const bool ylog = s.right ? o.y_right.log : o.y.log;
        ImVec2 prev;
        bool have = false;
        for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            if (!usable(s.x[i], o.x.log) || !usable(s.y[i], ylog)) {
                have = false;
                continue;
            }
            const ImVec2 p(fx(s.x[i]), fy(s.y[i], s.right));
            if (have && s.lines) dl->AddLine(prev, p, s.color, 2.0f);
            if (s.lines)
                dl->AddCircleFilled(p, 3.0f, s.color);
            else
                dl->AddRectFilled(ImVec2(p.x - 1.5f, p.y - 1.5f), ImVec2(p.x + 1.5f, p.y + 1.5f),
                                  s.color);
            prev = p;
            have = true;
        }
    }
    if (o.diagonal) {  // y = x over the part of the x range the left axis covers
        const double lo = std::max(o.x.log ? std::pow(10.0, x0) : x0,
                                   o.y.log ? std::pow(10.0, l0) : l0),
                     hi = std::min(o.x.log ? std::pow(10.0, x1) : x1,
                                   o.y.log ? std::pow(10.0, l1) : l1);
        if (lo < hi)
            dl->AddLine(ImVec2(fx(lo), fy(lo, false)), ImVec2(fx(hi), fy(hi, false)),
                        IM_COL32(200, 200, 200, 160), 1.0f);
    }
    if (o.marked && o.marked->first < series.size()) {
        const PlotSeries& s = series[o.marked->first];
        const size_t i = o.marked->second;
        if (i < s.x.size() && usable(s.x[i], o.x.log) &&
            usable(s.y[i], s.right ? o.y_right.log : o.y.log))
            dl->AddCircle(ImVec2(fx(s.x[i]), fy(s.y[i], s.right)), 7.0f,
                          IM_COL32(255, 255, 120, 255), 16, 2.0f);
    }
    for (size_t i = 0; i < series.size(); ++i) {
        const ImVec2 at = legend_at[i];
        dl->AddRectFilled(ImVec2(at.x, at.y + 3.0f), ImVec2(at.x + 10.0f, at.y + 13.0f),
                          series[i].color);
        dl->AddText(ImVec2(at.x + 14.0f, at.y), kTextColor, legend[i].c_str());
    }
    // The read-out of the nearest point within 10 pixels; a click picks it.
    PlotPick pick;
    if (hovered) {
        const ImVec2 m = ImGui::GetIO().MousePos;
        float best = 100.0f;
        std::optional<std::pair<size_t, size_t>> hit;
        for (size_t si = 0; si < series.size(); ++si) {
            const PlotSeries& s = series[si];
            for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
                if (!usable(s.x[i], o.x.log) || !usable(s.y[i], s.right ? o.y_right.log : o.y.log))
                    continue;
                const float dx = fx(s.x[i]) - m.x, dy = fy(s.y[i], s.right) - m.y;
                if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, hit = {{si, i}};
            }
        }
        if (hit) {
            const PlotSeries& s = series[hit->first];
            const size_t i = hit->second;
            const std::string tag =
                i < s.tags.size() ? "\n" + s.tag_name + " " + std::to_string(s.tags[i]) : "";
            ImGui::SetTooltip("%s%s\n%s = %.6g\n%s = %.6g", s.name.c_str(), tag.c_str(),
                              o.x.title.c_str(), s.x[i], (s.right ? o.y_right : o.y).title.c_str(),
                              s.y[i]);
            if (clicked) pick = hit;
        }
    }
    ImGui::PopID();
    return pick;
}

void draw_heat_table(const char* id, const std::string& row_name, std::span<const double> rows,
                     const std::string& column_name, std::span<const double> columns,
                     const std::vector<std::vector<double>>& values, const std::string& unit,
                     std::optional<std::pair<size_t, size_t>> marked) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& r : values)
        for (double v : r)
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit;
    if (!ImGui::BeginTable(id, int(columns.size()) + 1, flags)) return;
    ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s \\ %s", row_name.c_str(), column_name.c_str());
    for (double c : columns) {
        ImGui::TableNextColumn();
        ImGui::Text("%.4g", c);
    }
    for (size_t r = 0; r < rows.size(); ++r) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::Text("%.4g", rows[r]);
        for (size_t c = 0; c < columns.size(); ++c) {
            ImGui::TableNextColumn();
            const double v = r < values.size() && c < values[r].size()
                                 ? values[r][c]
                                 : std::numeric_limits<double>::quiet_NaN();
            if (!std::isfinite(v)) {
                ImGui::TextDisabled("-");
                continue;
            }
            const float f = hi > lo ? float((v - lo) / (hi - lo)) : 0.0f;
            const Rgba8 col = viridis(f);
            ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(col.r, col.g, col.b, 255));
            const bool is_marked = marked && marked->first == r && marked->second == c;
            const ImU32 text = f > 0.6f ? IM_COL32(0, 0, 0, 255) : IM_COL32(255, 255, 255, 255);
            ImGui::PushStyleColor(ImGuiCol_Text, text);
            ImGui::Text(is_marked ? "[%.4g]" : "%.4g", v);
            ImGui::PopStyleColor();
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("%s = %.6g\n%s = %.6g\n%.6g %s%s", row_name.c_str(), rows[r],
                                  column_name.c_str(), columns[c], v, unit.c_str(),
                                  is_marked ? "\nthe best setting" : "");
        }
    }
    ImGui::EndTable();
}

}  // namespace accelscope
