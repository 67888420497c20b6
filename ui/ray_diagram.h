#pragma once
// The ray-plane diagram of the stepper's current step (issue 19; core/stepper/ray_plane.h): the
// cross-sections of the boxes, kd voxels or grid cells the plane cuts, in the 3D overlay's colours
// (current, box hit, missed, on the stack, the second traversal's node), the ray as a line with
// its [t_min, t_max] segment, the current node's entry and exit distances and the closest hit.
// The app makes it from the replayed state; the panel draws it (ui/ray_diagram_panel.cpp) and
// exports it as SVG.
#include <cstdint>
#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "core/render/image.h"

namespace accelscope {

struct DiagramShape {
    enum class Kind : uint8_t { Polygon, Line, Mark } kind = Kind::Polygon;
    std::vector<glm::vec2> points;  // plane coordinates: the polygon, the line's ends, the mark
    Rgba8 color{255, 255, 255, 255};
    float width = 1.0f;  // outline or line width in pixels
    std::string text;    // a mark's label ("in 0.229")
    bool below = false;  // a mark's label under the line (exits), else above (entries)
};

struct RayDiagram {
    std::vector<DiagramShape> shapes;  // in drawing order
    glm::vec2 lo{0.0f}, hi{1.0f};      // the extent of what it shows (the fit view)
    std::vector<std::string> state;    // the traversal's state: node, stack or HDW11 state
    size_t sections = 0;               // polygons drawn (boxes the plane cuts)
    bool empty() const { return shapes.empty(); }
};

// The view of a w x h figure showing [lo, hi] (y up), zoomed by `zoom` about the centre and moved
// by `pan` pixels: plane point -> figure pixel.
struct DiagramView {
    glm::vec2 lo{0.0f}, hi{1.0f};
    float width = 1.0f, height = 1.0f, zoom = 1.0f;
    glm::vec2 pan{0.0f};
    glm::vec2 to_pixel(const glm::vec2& p) const;
};
DiagramView fit_view(const RayDiagram& d, float width, float height, float zoom = 1.0f,
                     glm::vec2 pan = glm::vec2(0.0f));

// The diagram as an SVG document of w x h pixels (the fit view), its state lines below the
// figure, and the legend of colours.
std::string ray_diagram_svg(const RayDiagram& d, uint32_t width, uint32_t height,
                            const std::string& title);

}  // namespace accelscope
