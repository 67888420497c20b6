#include "ui/ray_diagram.h"

#include <algorithm>
#include <cstdio>
#include <glm/common.hpp>

namespace accelscope {

glm::vec2 DiagramView::to_pixel(const glm::vec2& p) const {
    // One scale for both axes (the figure is not stretched), centred, y up.
    const glm::vec2 ext = glm::max(hi - lo, glm::vec2(1e-12f));
    const float s = std::min(width / ext.x, height / ext.y) * zoom;
    const glm::vec2 c = 0.5f * (lo + hi);
    return {0.5f * width + (p.x - c.x) * s + pan.x, 0.5f * height - (p.y - c.y) * s + pan.y};
}

DiagramView fit_view(const RayDiagram& d, float width, float height, float zoom, glm::vec2 pan) {
    DiagramView v;
    const glm::vec2 margin = 0.06f * glm::max(d.hi - d.lo, glm::vec2(1e-6f));
    v.lo = d.lo - margin;
    v.hi = d.hi + margin;
    v.width = width;
    v.height = height;
    v.zoom = zoom;
    v.pan = pan;
    return v;
}

namespace {

std::string rgb(Rgba8 c) {
    char b[32];
    std::snprintf(b, sizeof b, "rgb(%d,%d,%d)", c.r, c.g, c.b);
    return b;
}

std::string escaped(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else
            out += c;
    }
    return out;
}

}  // namespace

std::string ray_diagram_svg(const RayDiagram& d, uint32_t width, uint32_t height,
                            const std::string& title) {
    const float line_h = 16.0f;
    const float figure_h = float(height);
    const float total_h = figure_h + line_h * float(d.state.size() + 2);
    const DiagramView v = fit_view(d, float(width), figure_h);
    std::string s;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%u\" height=\"%.0f\" "
                  "viewBox=\"0 0 %u %.0f\" font-family=\"monospace\" font-size=\"12\">\n",
                  width, total_h, width, total_h);
    s += buf;
    s += "<title>" + escaped(title) + "</title>\n";
    std::snprintf(buf, sizeof buf, "<rect width=\"%u\" height=\"%.0f\" fill=\"rgb(24,26,32)\"/>\n",
                  width, total_h);
    s += buf;
    for (const DiagramShape& sh : d.shapes) {
        if (sh.kind == DiagramShape::Kind::Polygon) {
            s += "<polygon points=\"";
            for (const glm::vec2& p : sh.points) {
                const glm::vec2 q = v.to_pixel(p);
                std::snprintf(buf, sizeof buf, "%.2f,%.2f ", q.x, q.y);
                s += buf;
            }
            std::snprintf(buf, sizeof buf,
                          "\" fill=\"%s\" fill-opacity=\"0.12\" stroke=\"%s\" "
                          "stroke-width=\"%.1f\"/>\n",
                          rgb(sh.color).c_str(), rgb(sh.color).c_str(), sh.width);
            s += buf;
        } else if (sh.kind == DiagramShape::Kind::Line && sh.points.size() == 2) {
            const glm::vec2 a = v.to_pixel(sh.points[0]), b = v.to_pixel(sh.points[1]);
            std::snprintf(buf, sizeof buf,
                          "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" "
                          "stroke-width=\"%.1f\"/>\n",
                          a.x, a.y, b.x, b.y, rgb(sh.color).c_str(), sh.width);
            s += buf;
        } else if (sh.kind == DiagramShape::Kind::Mark && !sh.points.empty()) {
            const glm::vec2 a = v.to_pixel(sh.points[0]);
            std::snprintf(buf, sizeof buf,
                          "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" "
                          "stroke-width=\"2\"/>\n",
                          a.x, a.y - 7.0f, a.x, a.y + 7.0f, rgb(sh.color).c_str());
            s += buf;
            if (!sh.text.empty()) {
                std::snprintf(buf, sizeof buf, "<text x=\"%.2f\" y=\"%.2f\" fill=\"%s\">", a.x + 3,
                              sh.below ? a.y + 20.0f : a.y - 10.0f, rgb(sh.color).c_str());
                s += buf + escaped(sh.text) + "</text>\n";
            }
        }
    }
    float y = figure_h + line_h;
    for (const std::string& line : d.state) {
        std::snprintf(buf, sizeof buf, "<text x=\"8\" y=\"%.0f\" fill=\"rgb(220,220,220)\">", y);
        s += buf + escaped(line) + "</text>\n";
        y += line_h;
    }
    s += "</svg>\n";
    return s;
}

}  // namespace accelscope
