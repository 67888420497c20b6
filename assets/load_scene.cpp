#include "assets/load_scene.h"

#include "assets/procedural.h"

#include <chrono>

namespace accelscope {

const std::vector<std::string>& supported_extensions() {
    static const std::vector<std::string> ext = {".gltf", ".glb", ".obj", ".ply", ".off", ".stl"};
    return ext;
}

LoadResult load_scene(const std::string& spec, const JobControl& /*job*/) {
    const auto t0 = std::chrono::steady_clock::now();
    LoadResult r;
    const std::string prefix = "procedural:";
    if (spec.rfind(prefix, 0) == 0) {
        std::string rest = spec.substr(prefix.size());
        uint32_t n = 0;
        if (auto colon = rest.find(':'); colon != std::string::npos) {
            n = static_cast<uint32_t>(std::stoul(rest.substr(colon + 1)));
            rest = rest.substr(0, colon);
        }
        r.scene = make_procedural(rest, n);
        if (!r.scene) r.error = spec + ": unknown procedural scene";
    } else {
        r.error = spec + ": file loading is not built yet";
    }
    if (r.scene) {
        r.scene->name = spec;
        r.scene->stats.load_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return r;
}

}  // namespace accelscope
