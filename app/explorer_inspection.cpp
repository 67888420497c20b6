#include "app/explorer_inspection.h"

#include <cstdio>
#include <memory>

#include "app/view_click.h"
#include "core/accel/picking.h"
#include "core/grid/grid_queries.h"
#include "ui/active_structure.h"

namespace accelscope {

std::string ExplorerInspection::init() { return image_.init(); }

void ExplorerInspection::follow_active(ExplorerState& state) {
    const uint32_t serial = state.structures.active_serial();
    if (serial == serial_) return;
    serial_ = serial;
    job_.cancel();  // its image shows the previous tree
    have_image_ = false;
    state.tree_open.clear();
    state.selected_node = kInvalidId;
    const BuiltStructure* active = state.structures.active();
    state.tree.reset();
    state.tree_index.reset();
    state.kd_index.reset();
    state.grid_cells.reset();
    state.accel = Accel{};
    if (!active) return;
    state.accel.kind = active->kind;
    switch (active->kind) {
        case StructureKind::Bvh:
            state.tree = std::make_shared<const Bvh>(active->bvh);
            state.tree_index =
                std::make_shared<const BvhIndex>(index_bvh(*state.tree, scene_.size()));
            state.accel.bvh = state.tree;
            break;
        case StructureKind::Kdtree:
            state.accel.kd = active->kd;
            if (active->kd) state.kd_index = std::make_shared<const KdIndex>(index_kd(*active->kd));
            break;
        case StructureKind::Grid: {
            state.accel.grid = active->grid;
            if (active->grid)
                state.grid_cells =
                    std::make_shared<const std::vector<uint32_t>>(nonempty_cells(*active->grid));
            break;
        }
    }
    if (initial_node_ != kInvalidId) {
        state.selected_node = initial_node_;
        if (!has_selection(state)) {
            state.selected_node = kInvalidId;
            std::fprintf(stderr, "--select-node %u: %s has %zu %s, none selected\n", initial_node_,
                         active->name.c_str(), selectable_count(state),
                         active->kind == StructureKind::Grid ? "cells" : "nodes");
        }
        state.reveal_selected = true;
        initial_node_ = kInvalidId;
    }
}

void ExplorerInspection::update(ExplorerState& state, SceneView& view, uint32_t width,
                                uint32_t height, bool wait_for_image) {
    follow_active(state);
    if (!has_selection(state)) state.selected_node = kInvalidId;
    view.boxes().highlight(state.selected_node);

    if (!state.raytrace || state.accel.empty() || width == 0 || height == 0) {
        job_.cancel();
        have_image_ = false;
        state.raytrace_running = false;
        return;
    }
    RenderSettings settings;
    settings.mode = state.raytrace_mode;
    settings.width = width;
    settings.height = height;
    settings.camera = view.camera().camera();
    settings.legend =
        false;  // the View panel draws the colour bar: panels would hide one in the image
    job_.request(scene_, state.accel, settings);
    if (wait_for_image) job_.wait();
    // Progressive passes replace each other as they finish; headless runs wait for the full one.
    if (std::optional<RaytracePass> done = job_.take()) {
        image_.upload(done->result.image);
        have_image_ = true;
        state.raytrace_scale = done->result.heatmap_scale;
        state.raytrace_pass_scale = done->scale;
    }
    state.raytrace_running = job_.running();
    state.raytrace_progress = job_.progress();
}

uint32_t ExplorerInspection::pick(ExplorerState& state, const SceneView& view, uint32_t x,
                                  uint32_t y, uint32_t width, uint32_t height) const {
    if (state.accel.empty()) return kInvalidId;
    const Pick p = pick_pixel(scene_, state.accel, state.tree_index.get(), view.camera().camera(),
                              x, y, width, height);
    state.selected_node = p.leaf;
    state.reveal_selected = p.leaf != kInvalidId;
    return p.leaf;
}

void ExplorerInspection::handle_click(ExplorerState& state, const SceneView& view, uint32_t width,
                                      uint32_t height) const {
    uint32_t x, y;
    if (view_clicked(width, height, x, y)) pick(state, view, x, y, width, height);
}

void ExplorerInspection::draw(const ExplorerState& state, const SceneView& view, uint32_t width,
                              uint32_t height) const {
    ViewSettings settings = state.view;
    if (stepper_shown(state) && state.stepper.hide_structure_boxes) settings.show_boxes = false;
    if (replay_shown(state) && state.replay.hide_structure_boxes) settings.show_boxes = false;
    if (replay_shown(state) && state.replay.incremental())
        settings.show_mesh = false;  // drawn by the replay
    if (state.raytrace && have_image_) {
        image_.draw(width, height);
        view.draw_boxes_over(width, height, settings);
    } else {
        view.draw(width, height, settings);
    }
}

void ExplorerInspection::report(const ExplorerState& state) const {
    const uint32_t n = state.selected_node;
    if (state.tree && state.tree_index && has_selection(state)) {
        std::printf("selected   node %u: %s, depth %u, %u prims, SAH contribution %.6f\n", n,
                    state.tree->nodes[n].is_leaf() ? "leaf" : "inner", state.tree_index->depth[n],
                    state.tree_index->prims[n],
                    sah_contribution(*state.tree, n, state.built_params.cost));
    } else if (state.accel.kind == StructureKind::Kdtree && state.kd_index &&
               has_selection(state)) {
        const BuiltStructure* active = state.structures.active();
        std::printf("selected   kd node %u: %s, depth %u, %u references, SAH contribution %.6f\n",
                    n, state.accel.kd->nodes[n].is_leaf() ? "leaf" : "inner",
                    state.kd_index->depth[n], state.kd_index->refs[n],
                    kd_sah_contribution(*state.accel.kd, *state.kd_index, n,
                                        active ? active->cost() : SahCost{}));
    } else if (state.accel.kind == StructureKind::Grid && has_selection(state)) {
        const glm::uvec3 c = state.accel.grid->cell_coords(n);
        std::printf("selected   grid cell %u (%u, %u, %u): %u references\n", n, c.x, c.y, c.z,
                    state.accel.grid->cell_ref_count(n));
    }
    if (state.raytrace)
        std::printf("raytraced  %s, %s\n", render_mode_name(state.raytrace_mode),
                    have_image_ ? "image shown" : "no image yet");
}

}  // namespace accelscope
