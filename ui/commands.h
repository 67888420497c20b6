#pragma once
// What a panel asks the explorer to do: panels edit their slice of the state and push commands;
// the explorer's controllers act on them between the panels and the drawing
// (docs/architecture.md "The explorer").
#include <cstddef>
#include <string>
#include <vector>

namespace accelscope {

enum class CommandKind : uint8_t {
    Build,              // build a new structure with the Structure panel's settings
    CancelBuild,        // stop the running build
    ActivateStructure,  // index: make this structure of the list active
    DeleteStructure,    // index: remove it from the list
    OpenScene,          // text: a SCENE spec to load
    Screenshot,         // as F12
    Quit,
    ResetCamera,         // the benchmark camera
    FrameAll,            // fit the scene bounds
    FrameSelection,      // fit the selected node's box
    SelectNode,          // index: select this node of the active structure (tree view, links)
    StepperTypedRay,     // trace the typed ray
    OpenLesson,          // text: the lesson file to open (app/explorer/lesson.h)
    SaveLesson,          // text: the file to save the explorer's state to as a lesson
    ExportSteps,         // text: a .gif or a PNG folder; the range and view: the stepper's fields
    StepperSecondary,    // trace the bounce of the current ray's hit
    StepperRetrace,      // the traversals or any-hit changed: record again
    ReplayRecord,        // record the replay's source
    ReplayCancel,        // stop a recording running in the background
    ReplayAddStructure,  // put the optimised / built tree into the structure list
    StreamStart,
    StreamStop,
    StreamAddStructure,
    HybridDecide,        // run the HKH11 decision with the Hybrid panel's settings
    CostLabMeasure,      // measure the active structure with the Cost lab's batch
    CostLabSweep,        // run the Cost lab's sweep (stopping a running one)
    CostLabCancelSweep,  // stop it
    CostLabExport,       // write the sweep's JSON and CSV
};

struct Command {
    CommandKind kind;
    size_t index = 0;
    std::string text;
};

// The commands a frame's panels pushed, in order.
class Commands {
  public:
    void push(CommandKind kind, size_t index = 0, std::string text = {}) {
        list_.push_back({kind, index, std::move(text)});
    }
    // Removes and returns the commands of `kind` (a controller takes what it acts on).
    std::vector<Command> take(CommandKind kind) {
        std::vector<Command> out, rest;
        for (Command& c : list_) (c.kind == kind ? out : rest).push_back(std::move(c));
        list_ = std::move(rest);
        return out;
    }
    bool take_any(CommandKind kind) { return !take(kind).empty(); }
    bool empty() const { return list_.empty(); }
    const std::vector<Command>& list() const { return list_; }

  private:
    std::vector<Command> list_;
};

}  // namespace accelscope
