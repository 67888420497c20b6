#pragma once
// The explorer's panels, one file each. A panel draws the contents of its section (the layout,
// ui/layout.h, places it), edits only the slice of state it is given, and pushes what it asks
// for as commands; it never runs an algorithm (docs/architecture.md "The explorer").
#include "core/accel/accel_build.h"
#include "core/accel/node_table.h"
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

// The structure kind and its parameters, Build / Cancel / auto-rebuild.
void draw_structure_panel(BuildSettings& build, const BuildStatus& status,
                          const BuiltStructure* active, Commands& out);
// Which node boxes the overlay draws and how they are coloured, with a legend.
void draw_boxes_panel(ViewState& view, const ViewStatus& status, const NodeTable* nodes);
// What the 3D view shows (raster or ray traced) and the camera.
void draw_view_panel(ViewState& view, const ViewStatus& status, bool has_selection, Commands& out);
// gpu_upload_seconds < 0: no GPU tracer holds the active structure.
void draw_statistics_panel(const SceneInfo& scene, const BuiltStructure* active, double frame_ms,
                           double gpu_upload_seconds = -1.0);
// The comparison table of the built structures; choose the active one, delete one.
void draw_structures_panel(const StructureList& list, Commands& out);
void draw_messages_panel(MessageLog& log);
// The active structure as a lazily expanded tree (a grid: its non-empty cells).
void draw_tree_panel(const NodeTable* nodes, Selection& selection);
// The selected node: its contents, links to its relatives, its bytes as laid out.
void draw_node_inspector_panel(const NodeTable* nodes, Selection& selection,
                               const AccelBuildParams& settings);
// The traversal stepper (ui/stepper_state.h). `bvh_active`: the active structure is a BVH.
void draw_stepper_panel(StepperState& s, bool has_structure, bool bvh_active, Commands& out);
// The stepper's step in the plane through the ray (ui/ray_diagram.h).
void draw_ray_diagram_panel(StepperState& s, Commands& out);
// The BHH13 / BHH15 replay (ui/replay_state.h); `params`: what it records with.
void draw_replay_panel(ReplayState& s, BvhBuildParams& params, const BuiltStructure* active,
                       Commands& out);
// The HKH11 grid-or-hierarchy decision (ui/hybrid_state.h).
void draw_hybrid_panel(HybridPanelState& s, Commands& out);

// The cost lab (ui/cost_lab_state.h): the next build's parameters, the active structure's
// predicted and measured cost, sweeps.
void draw_cost_lab_panel(CostLabState& s, BuildSettings& build, const BuiltStructure* active,
                         Commands& out);
// File (open, recent, screenshot, quit), View (panels, Tab); returns the bar's height.
float draw_menu_bar(const SceneInfo& scene, LayoutState& layout, LessonState& lesson,
                    Commands& out);
// File > Open / Save lesson: the path dialog (pushes OpenLesson / SaveLesson).
void draw_lesson_dialog(LessonState& lesson, Commands& out);
// Under the stepper's or the replay's explanation: the teacher's note of this step, and the editor
// that attaches one to it or removes it.
void draw_lesson_note(LessonState& lesson, LessonNote::On on, size_t position);
// "Open scene": folders, supported files, procedural scenes, recent ones.
void draw_file_browser_panel(const SceneInfo& scene, Commands& out);

}  // namespace accelscope
