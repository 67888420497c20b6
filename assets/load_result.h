#pragma once
// What every loader returns: the scene, or an error naming the file and the problem (errors are
// values at the boundary, docs/architecture.md).
#include <optional>
#include <string>

#include "core/scene/scene.h"

namespace accelscope {

struct LoadResult {
    std::optional<Scene> scene;  // set on success
    std::string error;           // set on failure: "<file>: <problem>"
    explicit operator bool() const { return scene.has_value(); }
};

}  // namespace accelscope
