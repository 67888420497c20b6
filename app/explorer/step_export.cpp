#include "app/explorer/step_export.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/explorer/explorer_state.h"
#include "app/write_gif.h"
#include "app/write_png.h"
#include "render/readback.h"

namespace accelscope {

namespace {

Image crop(const Image& img, int x, int y, int w, int h) {
    x = std::clamp(x, 0, int(img.width));
    y = std::clamp(y, 0, int(img.height));
    w = std::clamp(w, 0, int(img.width) - x);
    h = std::clamp(h, 0, int(img.height) - y);
    Image out{uint32_t(w), uint32_t(h)};
    for (int r = 0; r < h; ++r)
        std::copy_n(img.pixels.begin() + (size_t(y + r) * img.width + size_t(x)), size_t(w),
                    out.pixels.begin() + size_t(r) * size_t(w));
    return out;
}

// a and b side by side, the lower one centred on a dark background.
Image beside(const Image& a, const Image& b) {
    const uint32_t h = std::max(a.height, b.height);
    Image out(a.width + b.width, h, Rgba8{24, 26, 32, 255});
    const auto put = [&](const Image& src, uint32_t x0) {
        const uint32_t y0 = (h - src.height) / 2;
        for (uint32_t r = 0; r < src.height; ++r)
            std::copy_n(src.pixels.begin() + size_t(r) * src.width, src.width,
                        out.pixels.begin() + (size_t(y0 + r) * out.width + x0));
    };
    put(a, 0);
    put(b, a.width);
    return out;
}

// The frame at w x h: cut, or padded with the background (the diagram's height follows its text).
Image fit_to(const Image& f, uint32_t w, uint32_t h) {
    Image out(w, h, Rgba8{24, 26, 32, 255});
    for (uint32_t r = 0; r < std::min(h, f.height); ++r)
        std::copy_n(f.pixels.begin() + size_t(r) * f.width, std::min(w, f.width),
                    out.pixels.begin() + size_t(r) * w);
    return out;
}

bool is_gif(const std::string& path) {
    return path.size() > 4 && path.compare(path.size() - 4, 4, ".gif") == 0;
}

}  // namespace

const char* export_of_name(StepExportRequest::Of of) {
    switch (of) {
        case StepExportRequest::Of::View:
            return "view";
        case StepExportRequest::Of::Diagram:
            return "diagram";
        case StepExportRequest::Of::Both:
            return "both";
    }
    return "?";
}

std::optional<StepExportRequest::Of> parse_export_of(const std::string& name) {
    for (auto of :
         {StepExportRequest::Of::View, StepExportRequest::Of::Diagram, StepExportRequest::Of::Both})
        if (name == export_of_name(of)) return of;
    return std::nullopt;
}

bool StepExport::start(ExplorerState& state, const StepExportRequest& request) {
    replay_ = !state.stepper.has_trace();
    const size_t end = replay_ ? state.replay.end_position() : state.stepper.end_position();
    if (replay_ && !state.replay.has_recording()) {
        state.log.error("export: no ray in the stepper and no replay recording to export");
        failed_ = true;
        return false;
    }
    const size_t to = std::min(request.to, end);
    if (request.from > to) {
        state.log.error("export: from " + std::to_string(request.from) + " is beyond the last " +
                        (replay_ ? "event " : "position ") + std::to_string(to));
        failed_ = true;
        return false;
    }
    request_ = request;
    positions_.clear();
    for (size_t p = request.from; p <= to; ++p) positions_.push_back(p);
    next_ = 0;
    set_ = false;
    frames_.clear();
    failed_ = false;
    active_ = true;
    t0_ = std::chrono::steady_clock::now();
    if (request.of != StepExportRequest::Of::View) {  // the diagram on screen, to be captured
        state.layout.set_open(PanelId::Diagram, true);
        state.layout.bottom_folded = false;
        state.layout.hidden = false;
    }
    state.stepper.playing = state.replay.playing = false;
    return true;
}

void StepExport::before_update(ExplorerState& state) {
    if (!active_ || set_) return;
    (replay_ ? state.replay.position : state.stepper.position) = positions_[next_];
}

Image StepExport::capture(const ExplorerState& state, const ViewRect& view, uint32_t win_w,
                          uint32_t win_h) const {
    const Image window = read_framebuffer(win_w, win_h);
    const Image v = crop(window, int(view.x), int(view.y), int(view.width), int(view.height));
    const glm::vec4 c = state.stepper.diagram_canvas;
    const Image d = crop(window, int(c.x), int(c.y), int(c.z), int(c.w));
    switch (request_.of) {
        case StepExportRequest::Of::View:
            return v;
        case StepExportRequest::Of::Diagram:
            return d.empty() ? v : d;
        case StepExportRequest::Of::Both:
            return d.empty() ? v : beside(v, d);
    }
    return v;
}

bool StepExport::after_frame(ExplorerState& state, const ViewRect& view, uint32_t win_w,
                             uint32_t win_h) {
    if (!active_) return false;
    if (!set_) {  // this frame replayed to the position; the next one shows it
        set_ = true;
        return false;
    }
    Image frame = capture(state, view, win_w, win_h);
    if (!frames_.empty() && (frame.width != frames_[0].width || frame.height != frames_[0].height))
        frame = fit_to(frame, frames_[0].width, frames_[0].height);
    frames_.push_back(std::move(frame));
    set_ = false;
    if (++next_ < positions_.size()) return false;
    finish(state);
    return true;
}

void StepExport::finish(ExplorerState& state) {
    active_ = false;
    const double capture_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::string written;
    for (const std::string& out : request_.outputs) {
        const auto t = std::chrono::steady_clock::now();
        std::string err;
        if (is_gif(out)) {
            err = write_gif(out, frames_, request_.delay_cs);
        } else {
            std::error_code ec;
            std::filesystem::create_directories(out, ec);
            if (ec) err = out + ": " + ec.message();
            for (size_t i = 0; err.empty() && i < frames_.size(); ++i) {
                char name[32];
                std::snprintf(name, sizeof name, "step-%04zu.png", positions_[i]);
                err = write_png((std::filesystem::path(out) / name).string(), frames_[i]);
            }
        }
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        if (!err.empty()) {
            state.log.error("export: " + err);
            failed_ = true;
            continue;
        }
        char line[200];
        std::snprintf(line, sizeof line, "%s%s (%.2f s)", written.empty() ? "" : ", ", out.c_str(),
                      s);
        written += line;
    }
    char text[400];
    std::snprintf(text, sizeof text,
                  "%zu %s %zu..%zu of the %s, %u x %u, captured in %.2f s; written: %s",
                  frames_.size(), replay_ ? "replay events" : "steps", positions_.front(),
                  positions_.back(), export_of_name(request_.of),
                  frames_.empty() ? 0u : frames_[0].width, frames_.empty() ? 0u : frames_[0].height,
                  capture_s, written.empty() ? "nothing" : written.c_str());
    summary_ = text;
    state.log.info("exported " + summary_);
    frames_.clear();
}

}  // namespace accelscope
