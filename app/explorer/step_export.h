#pragma once
// Exporting a step range (issue 19): the stepper's positions, or the replay's events, one frame
// each, of the 3D view, the ray-plane diagram or both side by side, as an animated GIF (a path
// ending in .gif) or numbered PNGs (any other path: a folder, step-0012.png...). Each position
// takes two frames: the first sets it (the update replays to it), the second draws the panels of
// that state and is captured; the explorer runs it inside its frame loop (`view --export`, the
// Ray diagram panel's export).
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/render/image.h"
#include "ui/layout.h"

namespace accelscope {

struct ExplorerState;

struct StepExportRequest {
    std::vector<std::string> outputs;  // .gif files and PNG folders
    size_t from = 0, to = ~size_t(0);  // positions, clamped to the recording's
    enum class Of : uint8_t { View, Diagram, Both } of = Of::View;
    int delay_cs = 12;  // the GIF's frame time
};
const char* export_of_name(StepExportRequest::Of of);  // "view", "diagram", "both"
std::optional<StepExportRequest::Of> parse_export_of(const std::string& name);

class StepExport {
  public:
    // Starts once the stepper has a trace (or, without one, the replay a recording); false and an
    // error in the log when neither does or the range is empty.
    bool start(ExplorerState& state, const StepExportRequest& request);
    bool active() const { return active_; }
    // Before the controllers' update: the next position.
    void before_update(ExplorerState& state);
    // After the frame is drawn, with the window's framebuffer bound: the capture; the outputs once
    // the last position is in. Returns true when the export finished in this frame.
    bool after_frame(ExplorerState& state, const ViewRect& view, uint32_t win_w, uint32_t win_h);
    const std::string& summary() const { return summary_; }  // of the last finished export
    bool failed() const { return failed_; }

  private:
    Image capture(const ExplorerState& state, const ViewRect& view, uint32_t win_w,
                  uint32_t win_h) const;
    void finish(ExplorerState& state);

    bool active_ = false, replay_ = false, failed_ = false;
    StepExportRequest request_;
    std::vector<size_t> positions_;
    size_t next_ = 0;
    bool set_ = false;  // the current position was set in an earlier frame
    std::vector<Image> frames_;
    std::chrono::steady_clock::time_point t0_;
    std::string summary_;
};

}  // namespace accelscope
