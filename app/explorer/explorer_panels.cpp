#include "app/explorer/explorer_panels.h"

#include "ui/panels.h"

namespace accelscope {

namespace {

// What the folded bottom strip says: the structures and the newest message.
std::string bottom_summary(const ExplorerState& s) {
    std::string text = std::to_string(s.structures.size()) + " structures";
    if (const BuiltStructure* a = s.structures.active()) text += ", active " + a->name;
    if (!s.log.entries().empty()) text += "  |  " + s.log.entries().back().text;
    return text;
}

}  // namespace

ViewRect draw_explorer_panels(ExplorerState& s) {
    const float menu = draw_menu_bar(s.scene, s.layout, s.lesson, s.commands);
    draw_lesson_dialog(s.lesson, s.commands);
    const BuiltStructure* active = s.structures.active();
    const NodeTable* nodes = s.active.nodes.get();
    const bool bvh_active = s.active.accel.get<Bvh>() != nullptr;
    const auto panel = [&](PanelId id) {
        switch (id) {
            case PanelId::Structure:
                draw_structure_panel(s.build, s.build_status, active, s.commands);
                break;
            case PanelId::Boxes:
                draw_boxes_panel(s.view, s.view_status, nodes);
                break;
            case PanelId::View:
                draw_view_panel(s.view, s.view_status, has_selection(s.active, s.selection),
                                s.commands);
                break;
            case PanelId::Statistics:
                draw_statistics_panel(s.scene, active, s.view_status.frame_ms,
                                      s.view_status.gpu_upload_seconds);
                break;
            case PanelId::Structures:
                draw_structures_panel(s.structures, s.commands);
                break;
            case PanelId::Messages:
                draw_messages_panel(s.log);
                break;
            case PanelId::Tree:
                draw_tree_panel(nodes, s.selection);
                break;
            case PanelId::NodeInspector:
                draw_node_inspector_panel(nodes, s.selection, s.build.next);
                break;
            case PanelId::Stepper:
                draw_stepper_panel(s.stepper, !s.active.accel.empty(), bvh_active, s.commands);
                if (s.stepper.has_trace())
                    draw_lesson_note(s.lesson, LessonNote::On::Stepper, s.stepper.position);
                break;
            case PanelId::Replay:
                draw_replay_panel(s.replay, s.build.next.bvh, active, s.commands);
                if (s.replay.has_recording())
                    draw_lesson_note(s.lesson, LessonNote::On::Replay, s.replay.position);
                break;
            case PanelId::Hybrid:
                draw_hybrid_panel(s.hybrid, s.commands);
                break;
            case PanelId::FileBrowser:
                draw_file_browser_panel(s.scene, s.commands);
                break;
            case PanelId::Diagram:
                draw_ray_diagram_panel(s.stepper, s.commands);
                break;
            case PanelId::CostLab:
                draw_cost_lab_panel(s.cost_lab, s.build, active, s.commands);
                break;
        }
    };
    return draw_layout(s.layout, menu, panel, bottom_summary(s));
}

}  // namespace accelscope
