#include "app/explorer/ray_diagram_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/constants.hpp>

#include "core/accel/traversals.h"
#include "core/observer/event_names.h"
#include "core/stepper/ray_plane.h"
#include "ui/stepper_colors.h"

namespace accelscope {

namespace {

std::string t_text(float t) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", double(t));
    return std::isinf(t) ? std::string(t > 0 ? "inf" : "-inf") : std::string(b);
}

void state_lines(const char* who, const TraceRecording& rec, const TraceState& st,
                 std::vector<std::string>& out) {
    std::string line = std::string(who) + traversal_name(rec.traversal) + ": event " +
                       std::to_string(st.applied) + " of " + std::to_string(rec.events.size());
    if (st.current != kInvalidId)
        line += ", node " + std::to_string(st.current) + " (" + visit_state_name(st.state) + ")";
    line += ", [t_min, t_max] = [" + t_text(st.t_min) + ", " + t_text(st.t_max) + "]";
    if (st.hit_prim != kInvalidId)
        line += ", hit prim " + std::to_string(st.hit_prim) + " at t " + t_text(st.hit_t);
    out.push_back(line);
    if (const char* no_stack = traversal_row(rec.traversal).no_stack) {
        out.push_back(std::string("  no stack: ") + no_stack);
    } else {
        std::string stack = "  stack (" + std::to_string(st.stack.size()) + ")";
        for (auto it = st.stack.rbegin(); it != st.stack.rend(); ++it)
            stack += std::string(it == st.stack.rbegin() ? ", top first: " : ", ") + "node " +
                     std::to_string(it->node) + " at t " + t_text(it->t);
        out.push_back(stack);
    }
}

}  // namespace

RayDiagram make_ray_diagram(const StepperState& s, const std::vector<BoxInstance>& boxes,
                            float t_end, float scene_far) {
    using namespace stepper_colors;
    RayDiagram d;
    if (!s.a || glm::length(s.ray.dir) == 0.0f) return d;
    const RayPlane plane = make_ray_plane(s.ray, s.diagram_up, glm::radians(s.diagram_angle));
    glm::vec2 lo(0.0f), hi(0.0f);
    const auto grow = [&](const glm::vec2& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    };
    for (const BoxInstance& b : boxes) {
        std::vector<glm::vec2> sec = box_section(plane, Aabb{b.bmin, b.bmax});
        if (sec.empty()) continue;
        const bool current = b.color == kCurrent;
        DiagramShape sh;
        sh.kind = sec.size() == 2 ? DiagramShape::Kind::Line : DiagramShape::Kind::Polygon;
        sh.points = std::move(sec);
        sh.color = b.color;
        sh.width = current ? 2.5f : 1.2f;
        for (const glm::vec2& p : sh.points) grow(p);
        d.sections += sh.kind == DiagramShape::Kind::Polygon;
        d.shapes.push_back(std::move(sh));
    }
    const TraceState& st = s.state_a;
    const float scale = plane.dir_length;  // x = t |d|
    const auto at = [&](float t) { return glm::vec2(t * scale, 0.0f); };
    const float t0 = std::max(s.ray.tmin, 0.0f);
    d.shapes.push_back({DiagramShape::Kind::Line, {at(t0), at(t_end)}, kRay, 1.5f, "", false});
    grow(at(t0));
    grow(at(t_end));
    const float seg_lo = std::max(st.t_min, 0.0f);
    const float seg_hi = std::isfinite(st.t_max) ? st.t_max : scene_far;
    if (seg_hi > seg_lo) {
        d.shapes.push_back(
            {DiagramShape::Kind::Line, {at(seg_lo), at(seg_hi)}, kSegment, 3.5f, "", false});
        d.shapes.push_back({DiagramShape::Kind::Mark,
                            {at(seg_lo)},
                            kSegment,
                            1.0f,
                            "t_min " + t_text(st.t_min),
                            false});
        if (std::isfinite(st.t_max))
            d.shapes.push_back({DiagramShape::Kind::Mark,
                                {at(seg_hi)},
                                kSegment,
                                1.0f,
                                "t_max " + t_text(st.t_max),
                                true});
    }
    // The current node's box tests: where the ray enters and leaves each box.
    for (const BoxSeen& b : st.node_boxes) {
        if (!b.hit) continue;
        d.shapes.push_back({DiagramShape::Kind::Mark,
                            {at(std::max(b.t_enter, t0))},
                            kVisited,
                            1.0f,
                            "in " + t_text(b.t_enter)});
        if (std::isfinite(b.t_exit))
            d.shapes.push_back({DiagramShape::Kind::Mark,
                                {at(b.t_exit)},
                                kVisited,
                                1.0f,
                                "out " + t_text(b.t_exit),
                                true});
    }
    if (st.hit_prim != kInvalidId)
        d.shapes.push_back({DiagramShape::Kind::Mark,
                            {at(st.hit_t)},
                            kHit,
                            1.0f,
                            "hit " + t_text(st.hit_t),
                            false});
    // The figure shows the sections (the ray is drawn from the camera, often far away); with
    // none, the whole ray.
    if (d.sections > 0) {
        lo = glm::vec2(1e30f);
        hi = glm::vec2(-1e30f);
        for (const DiagramShape& sh : d.shapes)
            if (sh.kind != DiagramShape::Kind::Mark && sh.color != kRay && sh.color != kSegment)
                for (const glm::vec2& p : sh.points) grow(p);
        lo.y = std::min(lo.y, 0.0f);  // the ray's line stays in view
        hi.y = std::max(hi.y, 0.0f);
    }
    // At least a square around the ray, so a thin section is not stretched.
    const float span = std::max(hi.x - lo.x, 1e-6f);
    lo.y = std::min(lo.y, -0.15f * span);
    hi.y = std::max(hi.y, 0.15f * span);
    d.lo = lo;
    d.hi = hi;
    state_lines("", *s.a, st, d.state);
    if (s.b) state_lines("compared: ", *s.b, s.state_b, d.state);
    return d;
}

}  // namespace accelscope
