#pragma once
// The options of the subcommands that trace rays (render, bench, trace, view): --isa, the
// instruction set of the SIMD kernels (core/simd/isa.h), and --camera, a camera in place of the
// benchmark camera.
#include <optional>
#include <string>

#include "app/cli/cli_common.h"
#include "core/render/camera.h"

namespace accelscope {

struct RayOptions {
    std::string isa = "auto";
    std::string camera;   // "EX,EY,EZ,TX,TY,TZ[,FOVY]"; empty: the benchmark camera
    int packet_size = 8;  // rays per packet of the packet traversals
};

void add_ray_options(CLI::App& cmd, RayOptions& o);

// Forces the ISA (auto: the best this CPU has) and sets the packet size. Returns kExitOk, or
// prints why the CPU cannot run it and returns kExitUsage.
int apply_isa_option(const RayOptions& o);

// The camera --camera names (checked: 6 or 7 finite numbers, eye and target apart, the field
// of view in (0, 180) degrees), or the benchmark camera of `bounds`; nullopt after printing the
// problem (the caller exits with kExitUsage).
std::optional<Camera> camera_or_report(const RayOptions& o, const Aabb& bounds);
// Just the check, for commands that want it before loading the scene ("" when fine).
std::string check_camera_option(const std::string& spec);

}  // namespace accelscope
