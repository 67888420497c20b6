#pragma once
// Everything the explorer shows and edits, as the slices its panels take (ui/*_state.h,
// ui/build_settings.h, ...): each panel edits its own slice and pushes commands; the controllers
// of app/explorer/ act on them (docs/architecture.md "The explorer").
#include "ui/active_structure.h"
#include "ui/build_settings.h"
#include "ui/commands.h"
#include "ui/cost_lab_state.h"
#include "ui/hybrid_state.h"
#include "ui/layout.h"
#include "ui/lesson_notes.h"
#include "ui/message_log.h"
#include "ui/replay_state.h"
#include "ui/scene_info.h"
#include "ui/stepper_state.h"
#include "ui/structure_list.h"
#include "ui/view_state.h"

namespace accelscope {

struct ExplorerState {
    SceneInfo scene;
    BuildSettings build;       // Structure panel: the next build
    BuildStatus build_status;  // set by the BuildController each frame
    StructureList structures;  // built side by side, one active
    ActiveStructure active;    // the active one's shared data and node table (Inspection)
    Selection selection;       // tree view, inspector, picking
    ViewState view;            // View and Boxes panels
    ViewStatus view_status;    // set by the app each frame
    StepperState stepper;
    ReplayState replay;
    HybridPanelState hybrid;
    CostLabState cost_lab;
    MessageLog log;
    LayoutState layout;
    LessonState lesson;  // File > Open / Save lesson, the teacher's notes
    Commands commands;   // pushed by this frame's panels and shortcuts
};

// The stepper's overlay is shown: its panel is open (Tab may hide it while presenting) and it
// has a traced ray.
inline bool stepper_shown(const ExplorerState& s) {
    return s.layout.is_open(PanelId::Stepper) && s.stepper.has_trace();
}

// The optimisation replay's overlay is shown: its panel is open and it has a recording.
inline bool replay_shown(const ExplorerState& s) {
    return s.layout.is_open(PanelId::Replay) && s.replay.has_recording();
}

}  // namespace accelscope
