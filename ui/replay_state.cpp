#include "ui/replay_state.h"

#include <algorithm>

namespace accelscope {

void replay_move(ReplayState& s, ReplayMove move) {
    if (!s.rec) return;
    const size_t end = s.end_position();
    switch (move) {
        case ReplayMove::Start:
            s.position = 0;
            break;
        case ReplayMove::Back:
            s.position = s.position > 0 ? std::min(end, s.position - 1) : 0;
            break;
        case ReplayMove::Forward:
            s.position = std::min(end, s.position + 1);
            break;
        case ReplayMove::NextUpdate:
            s.position = next_update_position(*s.rec, s.position);
            break;
        case ReplayMove::NextPass:
            s.position = next_pass_position(*s.rec, s.position);
            break;
        case ReplayMove::NextInsertion:
            s.position = next_insertion_position(*s.rec, s.position);
            break;
        case ReplayMove::NextGlobalUpdate:
            s.position = next_global_update_position(*s.rec, s.position);
            break;
        case ReplayMove::End:
            s.position = end;
            break;
    }
    if (move != ReplayMove::Forward) s.playing = false;
}

}  // namespace accelscope
