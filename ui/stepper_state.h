#pragma once
// What the traversal stepper panel (ui/stepper_panel.cpp) edits and shows (docs/algorithms.md
// sections 7 and 9). The panel chooses the ray and the traversals and moves the position; the app
// (app/explorer/stepper_controller.h) records the traversals of the ray on the active structure,
// replays the events up to the position, advances auto-play and draws the 3D overlay.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/accel/traversals.h"
#include "core/geometry/ray.h"
#include "core/observer/events.h"
#include "core/render/ray_gen.h"
#include "core/stepper/test_sequence.h"
#include "core/stepper/trace_replay.h"
#include "ui/predict_state.h"
#include "ui/ray_diagram.h"

namespace accelscope {

// One recorded traversal of the stepper's ray.
struct TraceRecording {
    StructureKind kind = StructureKind::Bvh;  // the structure it ran on (node ids are its own)
    Traversal traversal = Traversal::Stack;
    std::vector<Event> events;
    Hit hit;  // the traversal's result (prim kInvalidId: no hit)
};

enum class StepperRaySource : uint8_t { None, Pixel, Secondary, Typed };

struct StepperState {
    // The ray: picked by clicking the view (pick_armed: the next click picks instead of selecting
    // a leaf), a secondary ray from the current ray's hit, or typed in.
    StepperRaySource source = StepperRaySource::None;
    Ray ray;
    uint32_t pixel_x = 0, pixel_y = 0;  // source == Pixel
    bool pick_armed = false;
    glm::vec3 typed_origin{0.0f}, typed_dir{0.0f, 0.0f, 1.0f};
    float typed_tmin = 0.0f, typed_tmax = std::numeric_limits<float>::infinity();  // a lesson's
    Bounce bounce = Bounce::Mirror;
    uint32_t bounce_index = 0;  // the diffuse sample number

    // Any traversal of core/accel/traversal.h: the BVH ones run on the active structure, the
    // kd-tree and grid ones on a kd-tree / grid the stepper builds for the scene (default
    // parameters) in the background the first time one is chosen.
    Traversal traversal = Traversal::Stackless;
    bool side_by_side = false;  // a second traversal in lockstep on the box / primitive tests
    Traversal traversal_b = Traversal::StackAxis;
    std::string waiting_for;  // set by the app while the structure a traversal needs is being built
    bool any_hit = false;
    bool hide_structure_boxes = true;  // while a ray is shown, only the stepper's boxes are drawn

    // Recordings (set by the app; empty when there is no ray or no structure).
    std::shared_ptr<const TraceRecording> a, b;
    std::string structure_name;  // the structure they were recorded on

    // Position: events of `a` applied; side by side: tests applied by both (lockstep).
    size_t position = 0;
    bool playing = false;
    float speed = 8.0f;       // auto-play: positions per second
    double play_clock = 0.0;  // seconds of auto-play not yet turned into positions (app)

    // The replayed states at the position and the comparison of the two test sequences (app).
    TraceState state_a, state_b;
    SequenceComparison comparison;

    PredictState predict;  // predict mode: the next decision asked before it is shown

    // The ray-plane diagram (ui/ray_diagram.h): the plane holds the ray and `diagram_up` (the
    // camera's, set by the app) turned by diagram_angle degrees about the ray; made by the app at
    // each position, zoomed and panned by the panel, exported as SVG.
    float diagram_angle = 0.0f;
    glm::vec3 diagram_up{0.0f, 1.0f, 0.0f};
    RayDiagram diagram;
    float diagram_zoom = 1.0f;
    glm::vec2 diagram_pan{0.0f};
    std::string diagram_svg = "diagram.svg";  // the export's path
    std::string diagram_note;                 // what the last export did
    glm::vec4 diagram_canvas{0.0f};  // the figure's window rectangle (x, y, w, h), by the panel
    // Exporting steps from .. to (the panel's fields; app/explorer/step_export.h): of the view
    // (0), the diagram (1) or both (2), to a .gif or a PNG folder.
    int export_from = 0, export_to = 0, export_of = 0;
    std::string export_path = "steps.gif";

    static constexpr float kMinSpeed = 0.5f, kMaxSpeed = 500.0f;

    bool has_trace() const { return a != nullptr; }
    // The end of the scrubber: events of a, or, side by side, the larger test count.
    size_t end_position() const;
};

}  // namespace accelscope

namespace accelscope {

// Moves of the stepper's position (buttons, keys and auto-play all go through this).
enum class StepperMove : uint8_t { Start, Back, Forward, NextLeaf, NextHit, End };
void stepper_move(StepperState& s, StepperMove move);

// Events of each recording applied at the current position (side by side: the lockstep position).
size_t stepper_events_a(const StepperState& s);
size_t stepper_events_b(const StepperState& s);

}  // namespace accelscope
