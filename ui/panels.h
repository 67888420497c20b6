#pragma once
// The explorer's panels, one file each; draw_panels lays them out on first use.
#include "ui/explorer_state.h"

namespace accelscope {

void draw_structure_panel(ExplorerState& state);
void draw_boxes_panel(ExplorerState& state);
void draw_view_panel(ExplorerState& state);
void draw_statistics_panel(const ExplorerState& state);
void draw_structures_panel(ExplorerState& state);  // comparison table of the built structures
void draw_messages_panel(ExplorerState& state);
void draw_tree_panel(
    ExplorerState& state);  // lazily expanded tree of the active BVH / kd-tree; a grid's cells
void draw_node_inspector_panel(ExplorerState& state);  // the selected node (a grid: cell)
void draw_stepper_panel(ExplorerState& state);         // traversal stepper (ui/stepper_state.h)
void draw_replay_panel(ExplorerState& state);  // BHH13 optimisation replay (ui/replay_state.h)
void draw_hybrid_panel(
    ExplorerState& state);  // HKH11 grid-or-hierarchy decision (ui/hybrid_state.h)

void draw_menu_bar(ExplorerState& state);  // File (open, recent, screenshot, quit), View (panels)
void draw_file_browser_panel(
    ExplorerState& state);  // "Open scene": folders, supported files, procedural

// The panels' window titles, as ExplorerState::panel_open indexes them (also the settings' keys).
const std::array<const char*, kPanelCount>& panel_names();

void draw_panels(ExplorerState& state);

}  // namespace accelscope
