#include "app/cli/embree_reference.h"

#if ACCELSCOPE_HAVE_EMBREE

#include "app/cli/ray_chunks.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <embree3/rtcore.h>
#pragma GCC diagnostic pop

#include <chrono>
#include <cstring>
#include <limits>

namespace accelscope {

struct EmbreeReference::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::string last_error;

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

namespace {

void on_embree_error(void* user, RTCError /*code*/, const char* message) {
    static_cast<EmbreeReference::Impl*>(user)->last_error = message ? message : "unknown error";
}

std::string error_text(const EmbreeReference::Impl& impl, const char* what) {
    return std::string("Embree: ") + what + (impl.last_error.empty() ? "" : ": " + impl.last_error);
}

void to_embree(const Ray& r, RTCRayHit& rh) {
    rh.ray.org_x = r.origin.x;
    rh.ray.org_y = r.origin.y;
    rh.ray.org_z = r.origin.z;
    // Embree's interval is [tnear, tfar]: start where our ray starts, end at infinity like ours.
    rh.ray.tnear = r.tmin;
    rh.ray.dir_x = r.dir.x;
    rh.ray.dir_y = r.dir.y;
    rh.ray.dir_z = r.dir.z;
    rh.ray.time = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xffffffffu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace

bool embree_available() { return true; }

std::unique_ptr<EmbreeReference> EmbreeReference::create(const Scene& scene, std::string& error) {
    auto impl = std::make_unique<Impl>();
    impl->device = rtcNewDevice(nullptr);
    if (!impl->device) {
        error = std::string("Embree: cannot create a device (error ") +
                std::to_string(int(rtcGetDeviceError(nullptr))) + ")";
        return nullptr;
    }
    rtcSetDeviceErrorFunction(impl->device, on_embree_error, impl.get());

    const auto t0 = std::chrono::steady_clock::now();
    impl->scene = rtcNewScene(impl->device);
    if (!impl->scene) {
        error = error_text(*impl, "cannot create a scene");
        return nullptr;
    }
    const size_t n = scene.size();
    if (n > 0) {
        RTCGeometry geom = rtcNewGeometry(impl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        // Buffers Embree allocates itself carry the padding its SIMD loads need past the last
        // vertex, which a view of Scene::triangles would not.
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
        auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), n));
        if (!v || !idx) {
            rtcReleaseGeometry(geom);
            error = error_text(*impl, "cannot allocate the triangle buffers");
            return nullptr;
        }
        // Unshared vertices: triangle i uses vertices 3i..3i+2, so primID == scene triangle index.
        for (size_t i = 0; i < n; ++i) {
            std::memcpy(v + 9 * i, &scene.triangles[i], 9 * sizeof(float));
            idx[3 * i + 0] = uint32_t(3 * i + 0);
            idx[3 * i + 1] = uint32_t(3 * i + 1);
            idx[3 * i + 2] = uint32_t(3 * i + 2);
        }
        rtcCommitGeometry(geom);
        rtcAttachGeometryByID(impl->scene, geom, 0);
        rtcReleaseGeometry(geom);
    }
    rtcCommitScene(impl->scene);
    if (!impl->last_error.empty()) {
        error = error_text(*impl, "scene build failed");
        return nullptr;
    }
    std::unique_ptr<EmbreeReference> ref(new EmbreeReference(std::move(impl)));
    ref->build_seconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return ref;
}

EmbreeReference::EmbreeReference(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EmbreeReference::~EmbreeReference() = default;

void EmbreeReference::closest_batch(const Ray* rays, Hit* hits, size_t n) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t i = 0; i < n; ++i) {
        RTCRayHit rh;
        to_embree(rays[i], rh);
        rtcIntersect1(impl_->scene, &ctx, &rh);
        if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
            hits[i] = Hit{rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.primID};
    }
}

void EmbreeReference::closest_batch8(const Ray* rays, Hit* hits, size_t n) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t p = 0; p < n; p += 8) {
        alignas(32) int valid[8];
        RTCRayHit8 rh;  // RTCRay8/RTCHit8 are declared 32-byte aligned
        for (int k = 0; k < 8; ++k) {
            const size_t i = p + size_t(k);
            valid[k] = i < n ? -1 : 0;
            const Ray& r = i < n ? rays[i] : rays[0];  // masked lanes: any finite ray
            rh.ray.org_x[k] = r.origin.x;
            rh.ray.org_y[k] = r.origin.y;
            rh.ray.org_z[k] = r.origin.z;
            rh.ray.tnear[k] = r.tmin;
            rh.ray.dir_x[k] = r.dir.x;
            rh.ray.dir_y[k] = r.dir.y;
            rh.ray.dir_z[k] = r.dir.z;
            rh.ray.time[k] = 0.0f;
            rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
            rh.ray.mask[k] = 0xffffffffu;
            rh.ray.id[k] = 0;
            rh.ray.flags[k] = 0;
            rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect8(valid, impl_->scene, &ctx, &rh);
        for (int k = 0; k < 8 && p + size_t(k) < n; ++k)
            if (rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID)
                hits[p + size_t(k)] =
                    Hit{rh.ray.tfar[k], rh.hit.u[k], rh.hit.v[k], rh.hit.primID[k]};
    }
}

void EmbreeReference::trace(const std::vector<Ray>& rays, std::vector<Hit>& hits) const {
    hits.assign(rays.size(), Hit{});
    for_each_ray_chunk(rays.size(), [&](size_t begin, size_t end) {
        closest_batch(rays.data() + begin, hits.data() + begin, end - begin);
    });
}

void EmbreeReference::trace_packets8(const std::vector<Ray>& rays, std::vector<Hit>& hits) const {
    hits.assign(rays.size(), Hit{});
    for_each_ray_chunk(rays.size(), [&](size_t begin, size_t end) {
        closest_batch8(rays.data() + begin, hits.data() + begin, end - begin);
    });
}

bool EmbreeReference::packets8_supported() { return __builtin_cpu_supports("avx2"); }

}  // namespace accelscope

#else  // !ACCELSCOPE_HAVE_EMBREE

namespace accelscope {

struct EmbreeReference::Impl {};

bool embree_available() { return false; }

std::unique_ptr<EmbreeReference> EmbreeReference::create(const Scene&, std::string& error) {
    error = "Embree reference is not available in this build";
    return nullptr;
}

EmbreeReference::EmbreeReference(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EmbreeReference::~EmbreeReference() = default;
void EmbreeReference::trace(const std::vector<Ray>&, std::vector<Hit>& hits) const { hits.clear(); }
void EmbreeReference::closest_batch(const Ray*, Hit*, size_t) const {}
void EmbreeReference::closest_batch8(const Ray*, Hit*, size_t) const {}
void EmbreeReference::trace_packets8(const std::vector<Ray>&, std::vector<Hit>& hits) const {
    hits.clear();
}
bool EmbreeReference::packets8_supported() { return false; }

}  // namespace accelscope

#endif
