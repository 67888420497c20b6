#include "app/cli/cli_ray_options.h"

#include <cmath>
#include <iostream>

#include "app/cli/parse_list.h"
#include "core/simd/isa.h"
#include "core/wide/simd/kernel_dispatch.h"

namespace accelscope {

namespace {

std::optional<std::vector<float>> camera_numbers(const std::string& spec) {
    if (auto v = parse_list<float>(spec, 6)) return v;
    return parse_list<float>(spec, 7);
}

}  // namespace

void add_ray_options(CLI::App& cmd, RayOptions& o) {
    std::vector<std::string> isas{"auto"};
    for (Isa i : {Isa::Scalar, Isa::Sse42, Isa::Avx2, Isa::Avx512}) isas.emplace_back(isa_name(i));
    cmd.add_option("--isa", o.isa,
                   "instruction set of the wide BVHs' simd kernels: auto (the best this CPU has: " +
                       std::string(isa_name(best_isa())) + "), " + isa_names())
        ->check(CLI::IsMember(isas))
        ->capture_default_str();
    cmd.add_option("--packet-size", o.packet_size,
                   "rays per packet of the packet traversal: 8 (AVX2, AVX-512) or 16 (AVX-512)")
        ->check(CLI::IsMember({8, 16}))
        ->capture_default_str();
    cmd.add_option("--camera", o.camera,
                   "EX,EY,EZ,TX,TY,TZ[,FOVY]: eye, target and vertical field of view in degrees "
                   "(0..180, default 60), world up +Y; default: the benchmark camera");
}

int apply_isa_option(const RayOptions& o) {
    const std::optional<Isa> isa = o.isa == "auto" ? std::nullopt : parse_isa(o.isa);
    if (const std::string err = force_isa(isa); !err.empty()) {
        std::cerr << "--isa: " << err << "\n";
        return kExitUsage;
    }
    set_packet_size(o.packet_size);
    return kExitOk;
}

std::string check_camera_option(const std::string& spec) {
    if (spec.empty()) return {};
    const auto v = camera_numbers(spec);
    if (!v)
        return "--camera: '" + spec.substr(0, 80) +
               "' is not EX,EY,EZ,TX,TY,TZ or EX,EY,EZ,TX,TY,TZ,FOVY (6 or 7 numbers)";
    for (float x : *v)
        if (!std::isfinite(x)) return "--camera: '" + spec + "' has a number that is not finite";
    if ((*v)[0] == (*v)[3] && (*v)[1] == (*v)[4] && (*v)[2] == (*v)[5])
        return "--camera: the eye and the target are the same point";
    if (v->size() == 7 && !((*v)[6] > 0.0f && (*v)[6] < 180.0f))
        return "--camera: FOVY = " + std::to_string((*v)[6]) +
               " is outside the valid range (0, 180) degrees";
    return {};
}

std::optional<Camera> camera_or_report(const RayOptions& o, const Aabb& bounds) {
    if (o.camera.empty()) return Camera::benchmark(bounds);
    if (const std::string err = check_camera_option(o.camera); !err.empty()) {
        std::cerr << err << "\n";
        return std::nullopt;
    }
    const std::vector<float> v = *camera_numbers(o.camera);
    Camera c;
    c.eye = {v[0], v[1], v[2]};
    c.target = {v[3], v[4], v[5]};
    if (v.size() == 7) c.vfov_degrees = v[6];
    // A vertical view has no horizon to keep: +Z is up then, as for the benchmark camera.
    const glm::vec3 d = glm::normalize(c.target - c.eye);
    if (std::abs(d.y) > 0.999f) c.up = {0.0f, 0.0f, 1.0f};
    return c;
}

}  // namespace accelscope
