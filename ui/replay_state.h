#pragma once
// What the replay panel (ui/replay_panel.cpp) edits and shows (BHH13 and BHH15, docs/algorithms.md
// sections 5, 6 and 9). The panel asks for a recording and moves the position; the app
// (app/explorer/replay_controller.h) records, replays to the position, auto-plays and draws.
#include <cstdint>
#include <memory>
#include <string>

#include "core/bvh/replay/incremental_recording.h"
#include "core/bvh/replay/insertion_replay.h"
#include "ui/predict_state.h"

namespace accelscope {

// Whether an incremental build records the candidates and refits of its searches.
enum class SearchEvents : uint8_t { Auto, On, Off };  // Auto: on up to kRecordSearchEventsMaxPrims

struct ReplayState {
    // What Record records, with the Structure panel's parameters: BHH13 on a copy of the active
    // structure's tree, or BHH15 from nothing (an incremental build of the scene).
    RecordingKind source = RecordingKind::Optimisation;
    SearchEvents search_events = SearchEvents::Auto;

    // A recording running in the background (incremental builds; set by the app).
    bool recording = false;
    float record_progress = 0.0f;

    // The recording (set by the app; null before the first Record, or after a scene change).
    std::shared_ptr<const InsertionRecording> rec;
    std::string structure_name;  // the structure it was recorded on ("" for an incremental build)
    InsertionOptParams params;   // what it was recorded with

    // Position: events applied.
    size_t position = 0;
    bool playing = false;
    float speed = 200.0f;              // auto-play: events per second
    double play_clock = 0.0;           // seconds of auto-play not yet turned into events (app)
    bool hide_structure_boxes = true;  // while the replay shows, only its boxes are drawn
    // Incremental builds: the tree built so far is drawn to this depth (0: not drawn); the
    // triangles not yet inserted are drawn ghosted.
    int tree_depth = 5;
    static constexpr int kMaxTreeDepth = 16;

    InsertionStep step;    // at the position (app)
    PredictState predict;  // predict mode: where the next node is inserted, asked first

    // Streaming preview (BHH15, docs/algorithms.md section 6): the scene inserted on a background
    // job in chunks nearest the camera first, as geometry arriving over time, and the ray-traced
    // view rendered from the tree built so far after each chunk (app/explorer/streaming_preview.h).
    struct Stream {
        uint32_t chunks = 32;    // [1, kMaxChunks]
        float delay_ms = 50.0f;  // pause after each chunk [0, kMaxDelayMs]: the arrival rate
        uint32_t stop_after =
            0;               // > 0: stop once this many chunks are in (a partial scene to look at)
        bool shown = false;  // the viewport shows the preview (until closed)
        // Set by the app.
        bool running = false;
        uint64_t inserted = 0, total = 0;
        uint32_t chunks_done = 0;
        uint32_t renders = 0;   // previews rendered (passes of a newer tree)
        double seconds = 0.0;   // since the start (build and pauses)
        bool finished = false;  // all chunks inserted and the final global update done

        static constexpr uint32_t kMaxChunks = 4096;
        static constexpr float kMaxDelayMs = 2000.0f;
    } stream;

    static constexpr float kMinSpeed = 1.0f, kMaxSpeed = 100000.0f;

    bool has_recording() const { return rec != nullptr; }
    bool incremental() const { return rec && rec->kind == RecordingKind::IncrementalBuild; }
    size_t end_position() const { return rec ? rec->events.size() : 0; }
};

// Moves of the replay position (buttons, keys and auto-play go through this).
// NextInsertion and NextGlobalUpdate: incremental builds (the end of the next primitive's
// insertion, of the next global update).
enum class ReplayMove : uint8_t {
    Start,
    Back,
    Forward,
    NextUpdate,
    NextPass,
    NextInsertion,
    NextGlobalUpdate,
    End
};
void replay_move(ReplayState& s, ReplayMove move);

}  // namespace accelscope
