#pragma once
// Plots drawn with ImGui's draw lists (no plotting library is packaged): a line plot of one or
// more series against a shared x axis, with a left and an optional right y axis, ticks (1-2-5
// steps, or decades on a log scale) and their labels, axis titles with units, a legend, a marked
// point and the nearest point's read-out under the mouse (a click picks it); scatter plots with
// an optional y = x line; and a heat table of a value over two
// parameters. The Cost lab's sweeps use them (ui/cost_lab_panel.cpp).
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ui/imgui_include.h"

namespace accelscope {

struct PlotAxis {
    std::string title;  // with its unit: "ns per ray"
    bool log = false;
};

struct PlotSeries {
    std::string name;
    ImU32 color = IM_COL32(255, 255, 255, 255);
    std::vector<double> x, y;    // the same length; non-finite (or <= 0 on a log axis) skipped
    bool right = false;          // on the right y axis
    bool lines = true;           // false: a scatter plot (points only)
    std::vector<uint32_t> tags;  // per point, shown in the read-out as "tag_name N" (node ids)
    std::string tag_name;
};

struct PlotOptions {
    PlotAxis x, y, y_right;  // y_right: used when a series is on it
    float height = 220.0f;   // the plot's height; its width is the region's
    // A point drawn as a ring (the best setting): series index, point index.
    std::optional<std::pair<size_t, size_t>> marked;
    bool diagonal = false;  // the line y = x (left axis; a predicted-against-measured plot)
};

// The point under the mouse when the plot was clicked: series index, point index.
using PlotPick = std::optional<std::pair<size_t, size_t>>;

// "nice" tick positions covering [lo, hi]: 1-2-5 steps, or powers of ten on a log axis.
std::vector<double> plot_ticks(double lo, double hi, bool log);

PlotPick draw_line_plot(const char* id, std::span<const PlotSeries> series, const PlotOptions& o);

// A table of values[row][column] over two parameters, cells coloured by value (viridis; lower is
// darker) with the value written in, `marked` (row, column) outlined; hovering a cell shows both
// parameters and the value.
void draw_heat_table(const char* id, const std::string& row_name, std::span<const double> rows,
                     const std::string& column_name, std::span<const double> columns,
                     const std::vector<std::vector<double>>& values, const std::string& unit,
                     std::optional<std::pair<size_t, size_t>> marked);

}  // namespace accelscope
