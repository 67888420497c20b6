#include "app/active_overlay.h"

namespace accelscope {

void show_active(const ExplorerState& state, SceneView& view, uint32_t& tree_depth) {
    const BuiltStructure* a = state.structures.active();
    BoxOverlay& boxes = view.boxes();
    if (!a || a->empty()) {
        boxes.set_nodes({});
    } else {
        switch (a->kind) {
            case StructureKind::Bvh:
                boxes.set_nodes(overlay_nodes(a->bvh, a->cost()));
                break;
            case StructureKind::Kdtree:
                boxes.set_nodes(overlay_nodes(*a->kd, a->cost()));
                break;
            // A grid has no depths to colour by: its cells always show their reference counts.
            case StructureKind::Grid:
                boxes.set_nodes(overlay_nodes(*a->grid, a->cost()), BoxColorMode::PrimCount);
                break;
        }
    }
    tree_depth = boxes.tree_depth();
}

}  // namespace accelscope
