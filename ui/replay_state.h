#pragma once
// What the optimisation replay panel (ui/replay_panel.cpp) edits and shows (BHH13, ALGORITHMS.md
// sections 5 and 9). The panel asks for a recording and moves the position; the app
// (app/explorer_replay.h) optimises a copy of the active structure's tree with the BHH13
// parameters of the Structure panel while recording the events, replays them up to the position,
// advances auto-play and draws the 3D overlay.
#include <cstdint>
#include <memory>
#include <string>

#include "core/bvh/insertion_replay.h"

namespace accelscope {

struct ReplayState {
    // Requests the panel raises; the app clears them.
    bool record_requested = false;         // optimise a copy of the active tree, recording
    bool add_structure_requested = false;  // put the optimised tree into the structure list

    // The recording (set by the app; null before the first Record, or after a scene change).
    std::shared_ptr<const InsertionRecording> rec;
    std::string structure_name;  // the structure it was recorded on
    InsertionOptParams params;   // what it was recorded with

    // Position: events applied.
    size_t position = 0;
    bool playing = false;
    float speed = 200.0f;              // auto-play: events per second
    double play_clock = 0.0;           // seconds of auto-play not yet turned into events (app)
    bool hide_structure_boxes = true;  // while the replay shows, only its boxes are drawn

    InsertionStep step;  // at the position (app)

    static constexpr float kMinSpeed = 1.0f, kMaxSpeed = 100000.0f;

    bool has_recording() const { return rec != nullptr; }
    size_t end_position() const { return rec ? rec->events.size() : 0; }
};

// Moves of the replay position (buttons, keys and auto-play go through this).
enum class ReplayMove : uint8_t { Start, Back, Forward, NextUpdate, NextPass, End };
void replay_move(ReplayState& s, ReplayMove move);

}  // namespace accelscope
