#include "app/explorer_inspection.h"

#include "app/view_click.h"
#include "render/picking.h"

#include <cstdio>
#include <memory>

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
    if (!active) {
        state.tree.reset();
        state.tree_index.reset();
        return;
    }
    state.tree = std::make_shared<const Bvh>(active->bvh);
    state.tree_index = std::make_shared<const BvhIndex>(index_bvh(*state.tree, scene_.size()));
    if (initial_node_ != kInvalidId) {
        state.selected_node = initial_node_ < state.tree->nodes.size() ? initial_node_ : kInvalidId;
        if (state.selected_node == kInvalidId)
            std::fprintf(stderr, "--select-node %u: %s has %zu nodes, none selected\n", initial_node_,
                         active->name.c_str(), state.tree->nodes.size());
        state.reveal_selected = true;
        initial_node_ = kInvalidId;
    }
}

void ExplorerInspection::update(ExplorerState& state, SceneView& view, uint32_t width, uint32_t height,
                                bool wait_for_image) {
    follow_active(state);
    if (state.tree && state.selected_node >= state.tree->nodes.size()) state.selected_node = kInvalidId;
    view.boxes().highlight(state.selected_node);

    if (!state.raytrace || !state.tree || state.tree->empty() || width == 0 || height == 0) {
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
    settings.legend = false;  // the View panel draws the colour bar: panels would hide one in the image
    job_.request(scene_, state.tree, settings);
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

uint32_t ExplorerInspection::pick(ExplorerState& state, const SceneView& view, uint32_t x, uint32_t y,
                                  uint32_t width, uint32_t height) const {
    if (!state.tree || !state.tree_index) return kInvalidId;
    const Pick p = pick_pixel(scene_, *state.tree, *state.tree_index, view.camera().camera(), x, y, width, height);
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
    if (replay_shown(state) && state.replay.incremental()) settings.show_mesh = false;  // drawn by the replay
    if (state.raytrace && have_image_) {
        image_.draw(width, height);
        view.draw_boxes_over(width, height, settings);
    } else {
        view.draw(width, height, settings);
    }
}

void ExplorerInspection::report(const ExplorerState& state) const {
    if (state.tree && state.tree_index && state.selected_node < state.tree->nodes.size()) {
        const uint32_t n = state.selected_node;
        std::printf("selected   node %u: %s, depth %u, %u prims, SAH contribution %.6f\n", n,
                    state.tree->nodes[n].is_leaf() ? "leaf" : "inner", state.tree_index->depth[n],
                    state.tree_index->prims[n], sah_contribution(*state.tree, n, state.built_params.cost));
    }
    if (state.raytrace)
        std::printf("raytraced  %s, %s\n", render_mode_name(state.raytrace_mode),
                    have_image_ ? "image shown" : "no image yet");
}

}  // namespace accelscope
