#include "render/gpu_tracer.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "core/accel/structure_kinds.h"
#include "core/geometry/slab_scale.h"
#include "core/geometry/triangle.h"
#include "core/grid/grid.h"
#include "core/kdtree/kd_node.h"
#include "core/wide/wide_bvh.h"
#include "render/compute_shader.h"
#include "render/gl.h"
#include "render/shaders/trace_bvh.glsl.h"
#include "render/shaders/trace_common.glsl.h"
#include "render/shaders/trace_grid.glsl.h"
#include "render/shaders/trace_kd.glsl.h"
#include "render/shaders/trace_wide.glsl.h"

namespace accelscope {

namespace {

constexpr const char* kCommonFile = "render/shaders/trace_common.glsl";

// One compute kernel: the traversal it runs, the kind it reads, its source and defines. The wide
// kernels follow the wide BVHs' reference traversal ("scalar"), whose tests and order the SIMD
// kernels share; their stacks hold (W - 1) * depth + 1 entries, checked at upload.
struct KernelRow {
    Traversal traversal;
    StructureKind kind;
    const char* file;
    const char* source;
    const char* defines;
    int width;  // wide BVHs: W, else 0
};

constexpr int kWideStack4 = 3 * 40 + 1, kWideStack8 = 7 * 24 + 1;
constexpr const char* kKdFile = "render/shaders/trace_kd.glsl";
// The persistent variant's main(); subgroup ballots where the GL has them (trace_common.glsl).
constexpr const char* kPersistentDefines =
    "#define PERSISTENT 1\n#extension GL_ARB_shader_ballot : enable\n"
    "#extension GL_ARB_gpu_shader_int64 : enable\n";

const KernelRow kKernels[] = {
    {Traversal::Stack, StructureKind::Bvh, "render/shaders/trace_bvh.glsl", shaders::k_trace_bvh,
     "", 0},
    {Traversal::Stackless, StructureKind::Bvh, "render/shaders/trace_bvh.glsl",
     shaders::k_trace_bvh, "#define TRAVERSAL_STACKLESS 1\n", 0},
    {Traversal::Bvh4Scalar, StructureKind::Bvh4, "render/shaders/trace_wide.glsl",
     shaders::k_trace_wide, "#define WIDTH 4\n#define STACK_SIZE 121\n", 4},
    {Traversal::Bvh8Scalar, StructureKind::Bvh8, "render/shaders/trace_wide.glsl",
     shaders::k_trace_wide, "#define WIDTH 8\n#define STACK_SIZE 169\n", 8},
    {Traversal::GridDda, StructureKind::Grid, "render/shaders/trace_grid.glsl",
     shaders::k_trace_grid, "", 0},
    {Traversal::KdRecursive, StructureKind::Kdtree, kKdFile, shaders::k_trace_kd,
     "#define KD_RECURSIVE 1\n", 0},
    {Traversal::KdSequential, StructureKind::Kdtree, kKdFile, shaders::k_trace_kd,
     "#define KD_SEQUENTIAL 1\n", 0},
    {Traversal::KdRestart, StructureKind::Kdtree, kKdFile, shaders::k_trace_kd,
     "#define KD_RESTART 1\n", 0},
    {Traversal::KdPushDown, StructureKind::Kdtree, kKdFile, shaders::k_trace_kd,
     "#define KD_PUSHDOWN 1\n", 0},
    {Traversal::KdRopes, StructureKind::Kdtree, kKdFile, shaders::k_trace_kd,
     "#define KD_ROPES 1\n", 0},
    {Traversal::KdShortStack, StructureKind::Kdtree, kKdFile, shaders::k_trace_kd,
     "#define KD_SHORT_STACK 1\n", 0},
};
static_assert(kWideStack4 == 121 && kWideStack8 == 169, "the STACK_SIZE defines above");

const KernelRow* row_of(Traversal t) {
    for (const KernelRow& r : kKernels)
        if (r.traversal == t) return &r;
    return nullptr;
}

// The bindings of trace_common.glsl and the kernels. A kind's arrays go where gpu_arrays()'s
// names say (upload): nodes (a grid's cell offsets) to 2, prim_index to 4, voxels to 7 and its
// other array (parents, blocks, a grid's references, ropes) to 3.
enum Buffer {
    kRays,
    kTris,
    kNodes,
    kParents,
    kPrimIndex,
    kHits,
    kCounts,
    kVoxels,
    kPool,  // the persistent schedule's counter and ray indices
    kBufferCount
};

constexpr uint32_t kCutLoop = 0xfffffffeu, kStackFull = 0xfffffffdu;
constexpr uint32_t kNotTraced = 0xfffffffcu;  // the persistent pool's mark of a ray not stored

// The ray indices of a w-wide image in 8 x 8 tiles, tile rows top to bottom.
std::vector<uint32_t> tile_order(size_t n, uint32_t w) {
    const uint32_t h = uint32_t(n / w);
    std::vector<uint32_t> order;
    order.reserve(n);
    for (uint32_t ty = 0; ty < h; ty += 8)
        for (uint32_t tx = 0; tx < w; tx += 8)
            for (uint32_t y = ty; y < std::min(h, ty + 8); ++y)
                for (uint32_t x = tx; x < std::min(w, tx + 8); ++x) order.push_back(y * w + x);
    return order;
}

// A ray as the kernels read it (trace_common.glsl's GpuRay): the CPU's per-ray constants.
struct GpuRay {
    float org_tmin[4], dir_tmax[4], inv_flags[4], shear[4];
};
static_assert(sizeof(GpuRay) == 64);

GpuRay pack(const Ray& r) {
    const RayBoxPrecomp rb(r);
    const WatertightRay wr(r);
    GpuRay g{};
    for (int a = 0; a < 3; ++a) {
        g.org_tmin[a] = r.origin[a];
        g.dir_tmax[a] = r.dir[a];
        g.inv_flags[a] = rb.inv_dir[a];
    }
    g.org_tmin[3] = r.tmin;
    g.dir_tmax[3] = r.tmax;
    const uint32_t flags = uint32_t(wr.kx) | uint32_t(wr.ky) << 2 | uint32_t(wr.kz) << 4 |
                           uint32_t(rb.dir_neg[0]) << 6 | uint32_t(rb.dir_neg[1]) << 7 |
                           uint32_t(rb.dir_neg[2]) << 8 | uint32_t(wr.precise) << 9;
    std::memcpy(&g.inv_flags[3], &flags, sizeof flags);
    g.shear[0] = wr.sx;
    g.shear[1] = wr.sy;
    g.shear[2] = wr.sz;
    return g;
}

}  // namespace

struct GpuTracer::Program {
    GLuint id = 0;
    GLint count = -1, any = -1, far_scale = -1, two = -1;
    ~Program() {
        if (id) glDeleteProgram(id);
    }
};

namespace {

std::unique_ptr<GpuTracer::Program> build(const std::string& defines, const std::string& common,
                                          const std::string& kernel, const char* kernel_file,
                                          std::string& error);

}  // namespace

const char* gpu_schedule_name(GpuSchedule s) {
    switch (s) {
        case GpuSchedule::Rows:
            return "rows";
        case GpuSchedule::Tiles:
            return "tiles";
        case GpuSchedule::Persistent:
            return "persistent";
    }
    return "?";
}

std::optional<GpuSchedule> parse_gpu_schedule(std::string_view name) {
    for (GpuSchedule s : {GpuSchedule::Rows, GpuSchedule::Tiles, GpuSchedule::Persistent})
        if (name == gpu_schedule_name(s)) return s;
    return std::nullopt;
}

const char* GpuTracer::common_source() { return shaders::k_trace_common; }

std::unique_ptr<GpuTracer> GpuTracer::create(std::string& error) {
    return create_from(shaders::k_trace_common, "", error);
}

std::unique_ptr<GpuTracer> GpuTracer::create_from(const std::string& common,
                                                  const std::string& kernel, std::string& error) {
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 43) {
        error = "the GPU tracer needs OpenGL 4.3 compute shaders; this context is " +
                std::to_string(major) + "." + std::to_string(minor);
        return nullptr;
    }
    std::unique_ptr<GpuTracer> t(new GpuTracer());
    for (const KernelRow& k : kKernels) {
        std::unique_ptr<Program> p =
            build(k.defines, common, kernel.empty() ? k.source : kernel, k.file, error);
        if (!p) {
            error = std::string("GPU kernel '") + structure_name(k.kind) + " " +
                    traversal_name(k.traversal) + "': " + error;
            return nullptr;
        }
        t->programs_.push_back(std::move(p));
    }
    t->persistent_.resize(t->programs_.size());
    t->common_ = common;
    t->kernel_ = kernel;
    glCreateBuffers(kBufferCount, t->buffers_);
    glCreateQueries(GL_TIME_ELAPSED, 1, &t->query_);
    return t;
}

namespace {

std::unique_ptr<GpuTracer::Program> build(const std::string& defines, const std::string& common,
                                          const std::string& kernel, const char* kernel_file,
                                          std::string& error) {
    const GLuint id = compile_compute(defines, common, kCommonFile, kernel, kernel_file, error);
    if (!id) return nullptr;
    auto p = std::make_unique<GpuTracer::Program>();
    p->id = id;
    p->count = glGetUniformLocation(p->id, "u_count");
    p->any = glGetUniformLocation(p->id, "u_any");
    p->far_scale = glGetUniformLocation(p->id, "u_far_scale");
    p->two = glGetUniformLocation(p->id, "u_two");
    return p;
}

}  // namespace

GpuTracer::~GpuTracer() {
    glDeleteBuffers(kBufferCount, buffers_);
    if (query_) glDeleteQueries(1, &query_);
}

std::span<const Traversal> GpuTracer::traversals() {
    static const std::vector<Traversal> all = [] {
        std::vector<Traversal> t;
        for (const KernelRow& k : kKernels) t.push_back(k.traversal);
        return t;
    }();
    return all;
}

bool GpuTracer::has_kernel(Traversal t) { return row_of(t) != nullptr; }

std::string GpuTracer::kernel_names() {
    std::string names;
    for (const KernelRow& k : kKernels)
        names += std::string(names.empty() ? "" : ", ") + structure_name(k.kind) + " " +
                 traversal_name(k.traversal);
    return names;
}

std::string GpuTracer::upload_triangles(const Scene& scene) {
    scene_uploaded_ = false;
    const size_t bytes = scene.triangles.size() * sizeof(Triangle);
    GLint64 limit = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &limit);
    if (GLint64(bytes) > limit)
        return "the triangles array (" + std::to_string(bytes) +
               " bytes) exceeds this GPU's GL_MAX_SHADER_STORAGE_BLOCK_SIZE (" +
               std::to_string(limit) + " bytes)";
    glNamedBufferData(buffers_[kTris], GLsizeiptr(std::max<size_t>(bytes, 16)),
                      bytes ? scene.triangles.data() : nullptr, GL_STATIC_DRAW);
    triangles_ = uint32_t(scene.triangles.size());
    bounds_ = scene.bounds;
    scene_uploaded_ = true;
    return {};
}

std::string GpuTracer::upload_scene(const Scene& scene, double* seconds) {
    const auto start = std::chrono::steady_clock::now();
    structure_ = Accel{};
    if (std::string err = upload_triangles(scene); !err.empty()) return err;
    glFinish();
    if (seconds)
        *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return {};
}

std::string GpuTracer::upload(const Scene& scene, const Accel& accel, double* seconds) {
    const auto start = std::chrono::steady_clock::now();
    structure_ = Accel{};
    const KernelRow* kernel = nullptr;
    for (const KernelRow& k : kKernels)
        if (k.kind == accel.kind()) kernel = &k;
    if (!kernel)
        return std::string("the GPU tracer has kernels for ") + kernel_names() + "; " +
               structure_name(accel.kind()) + " has none yet";
    if (kernel->width && !accel.empty()) {
        const uint32_t depth =
            kernel->width == 4 ? accel.get<Bvh4>()->depth : accel.get<Bvh8>()->depth;
        const uint32_t need = uint32_t(kernel->width - 1) * depth + 1;
        const uint32_t have = kernel->width == 4 ? kWideStack4 : kWideStack8;
        if (need > have)
            return std::string("this ") + structure_name(accel.kind()) + " is " +
                   std::to_string(depth) + " levels deep; its GPU kernel's stack holds " +
                   std::to_string(have) + " entries, " + std::to_string(need) + " are needed";
    }
    GLint64 limit = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &limit);
    struct Upload {
        const char* name;
        const void* data;
        size_t bytes;
        Buffer to;
    };
    std::vector<Upload> uploads;
    if (!accel.empty())
        for (const GpuArray& a : adapter_of(accel.kind()).gpu_arrays(accel)) {
            const std::string n = a.name;
            const Buffer to = n == "nodes" || n == "cell_start" ? kNodes
                              : n == "prim_index"               ? kPrimIndex
                              : n == "voxels"                   ? kVoxels
                                                                : kParents;
            uploads.push_back({a.name, a.data, a.bytes, to});
        }
    for (const Upload& u : uploads)
        if (GLint64(u.bytes) > limit)
            return std::string("the ") + u.name + " array (" + std::to_string(u.bytes) +
                   " bytes) exceeds this GPU's GL_MAX_SHADER_STORAGE_BLOCK_SIZE (" +
                   std::to_string(limit) + " bytes)";
    if (std::string err = upload_triangles(scene); !err.empty()) return err;
    for (const Upload& u : uploads)  // a zero-sized store is not allowed: keep 16 bytes
        glNamedBufferData(buffers_[u.to], GLsizeiptr(std::max<size_t>(u.bytes, 16)),
                          u.bytes ? u.data : nullptr, GL_STATIC_DRAW);
    glFinish();
    structure_ = accel;
    if (seconds)
        *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return {};
}

// The persistent schedule's rounds over one chunk of n rays: every ray goes into the pool; after
// a dispatch, the rays that were cut (a loop of the traversal ended early) or never fetched go
// into the pool of the next round. On a GPU one round does; llvmpipe's loop budget (65,535 loop
// iterations per invocation, over all its loops: an invocation that traced many rays runs out)
// ends invocations early, and the next round traces the rest afresh. A round that finishes no
// ray is an error (a ray beyond the step budget on its own).
template <class Dispatch>
std::string GpuTracer::run_pool(size_t n, uint32_t groups, std::vector<uint32_t>& hits,
                                Dispatch&& dispatch) {
    std::vector<uint32_t> pool(n + 1);
    for (size_t i = 0; i < n; ++i) pool[i + 1] = uint32_t(i);
    const uint32_t untraced[4] = {0, 0, 0, kNotTraced};
    glClearNamedBufferData(buffers_[kHits], GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT,
                           untraced);
    const GLuint workers = groups ? groups : kPersistentGroups;
    for (uint32_t round = 1;; ++round) {
        const size_t count = pool.size() - 1;
        pool[0] = 0;  // pool_next
        glNamedBufferData(buffers_[kPool], GLsizeiptr(pool.size() * 4), pool.data(),
                          GL_STREAM_DRAW);
        dispatch(std::min<GLuint>(workers, GLuint((count + 63) / 64)), count);
        last_rounds_ = std::max(last_rounds_, round);
        std::vector<uint32_t> again(1);
        for (size_t k = 1; k < pool.size(); ++k) {
            const uint32_t prim = hits[4 * size_t(pool[k]) + 3];
            if (prim == kCutLoop || prim == kNotTraced) again.push_back(pool[k]);
        }
        if (again.size() == 1) return {};
        if (again.size() == pool.size())
            return std::to_string(again[1]) +
                   ": the GPU traversal ran out of its step budget, or a shader loop was cut "
                   "(llvmpipe's loop budget), on its own";
        pool = std::move(again);
    }
}

void GpuTracer::stage_chunk(std::span<const Ray> rays) {
    const size_t n = rays.size();
    std::vector<GpuRay> packed(n);
    for (size_t i = 0; i < n; ++i) packed[i] = pack(rays[i]);
    glNamedBufferData(buffers_[kRays], GLsizeiptr(n * sizeof(GpuRay)), packed.data(),
                      GL_STREAM_DRAW);
    glNamedBufferData(buffers_[kHits], GLsizeiptr(n * 16), nullptr, GL_STREAM_READ);
    glNamedBufferData(buffers_[kCounts], GLsizeiptr(n * 8), nullptr, GL_STREAM_READ);
}

std::string GpuTracer::take_results(size_t first, size_t n, const std::vector<uint32_t>& hits,
                                    GpuTraceResult& out) {
    std::vector<uint32_t> counts(n * 2);
    glGetNamedBufferSubData(buffers_[kCounts], 0, GLsizeiptr(n * 8), counts.data());
    for (size_t i = 0; i < n; ++i) {
        const uint32_t* h = &hits[4 * i];
        if (h[3] == kCutLoop)
            return "ray " + std::to_string(first + i) +
                   ": the GPU traversal ran out of its step budget, or a shader loop was cut "
                   "(llvmpipe's loop budget)";
        if (h[3] == kStackFull)
            return "ray " + std::to_string(first + i) + ": the GPU kernel's stack overflowed";
        Hit& o = out.hits[first + i];
        if (h[3] != kInvalidId) {
            std::memcpy(&o.t, &h[0], 4);
            std::memcpy(&o.u, &h[1], 4);
            std::memcpy(&o.v, &h[2], 4);
            o.prim = h[3];
        }
        out.box_tests[first + i] = counts[2 * i];
        out.prim_tests[first + i] = counts[2 * i + 1];
    }
    return {};
}

// DACRT over the uploaded triangles, kChunk rays per run of render/gpu_dacrt.h; its hits come
// back as the kernels' do (a ray its recomputation rejects is marked as a cut loop).
std::string GpuTracer::trace_dacrt(std::span<const Ray> rays, const GpuTraceRequest& request,
                                   GpuTraceResult& out) {
    const auto start = std::chrono::steady_clock::now();
    if (!scene_uploaded_) return "nothing uploaded to the GPU tracer";
    if (!dacrt_) {
        std::string error;
        dacrt_ = GpuDacrt::create(error);
        if (!dacrt_) return error;
    }
    out = GpuTraceResult{};
    out.hits.assign(rays.size(), Hit{});
    out.box_tests.assign(rays.size(), 0);
    out.prim_tests.assign(rays.size(), 0);
    std::vector<uint32_t> hits;
    for (size_t first = 0; first < rays.size(); first += kChunk) {
        const size_t n = std::min(kChunk, rays.size() - first);
        stage_chunk(rays.subspan(first, n));
        const uint32_t zero = 0;
        glClearNamedBufferData(buffers_[kCounts], GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
        for (Buffer b : {kRays, kTris, kHits, kCounts})
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(b), buffers_[b]);
        glFinish();  // the uploads are not timed
        GpuDacrtReport report;
        if (std::string err = dacrt_->trace(uint32_t(n), triangles_, bounds_,
                                            request.dacrt_counts ? buffers_[kCounts] : 0u, report,
                                            request.dacrt_batch, request.dacrt_records);
            !err.empty())
            return err;
        out.dispatch_seconds += report.gpu_seconds;
        GpuDacrtReport& total = out.dacrt;  // summed over the chunks; the last one's pool
        total.gpu_seconds += report.gpu_seconds;
        total.batches += report.batches;
        total.batch_rays = report.batch_rays;
        total.rounds += report.rounds;
        total.dispatches += report.dispatches;
        total.grows += report.grows;
        total.tasks += report.tasks;
        total.box_tests += report.box_tests;
        total.prim_tests += report.prim_tests;
        total.id_slots = std::max(total.id_slots, report.id_slots);
        total.pool = std::move(report.pool);
        hits.resize(n * 4);
        glGetNamedBufferSubData(buffers_[kHits], 0, GLsizeiptr(n * 16), hits.data());
        if (std::string err = take_results(first, n, hits, out); !err.empty()) return err;
    }
    out.timer_used = false;
    out.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return {};
}

std::string GpuTracer::trace(std::span<const Ray> rays, const GpuTraceRequest& request,
                             GpuTraceResult& out) {
    if (request.method == GpuMethod::Dacrt) return trace_dacrt(rays, request, out);
    const auto start = std::chrono::steady_clock::now();
    if (!structure_.has_data()) return "nothing uploaded to the GPU tracer";
    const KernelRow* k = row_of(request.traversal);
    if (!k || k->kind != structure_.kind())
        return std::string("traversal '") + traversal_name(request.traversal) +
               "' has no GPU kernel for the uploaded " + structure_name(structure_.kind()) +
               " (GPU kernels: " + kernel_names() + ")";
    if (request.schedule == GpuSchedule::Tiles) {
        // Rays in tile order, traced as rows, results put back in the caller's order.
        if (request.image_width == 0 || rays.size() % request.image_width != 0)
            return "the tiles schedule needs the rays of an image (image_width)";
        const std::vector<uint32_t> order = tile_order(rays.size(), request.image_width);
        std::vector<Ray> tiled(rays.size());
        for (size_t i = 0; i < order.size(); ++i) tiled[i] = rays[order[i]];
        GpuTraceRequest rows = request;
        rows.schedule = GpuSchedule::Rows;
        GpuTraceResult t;
        if (std::string err = trace(tiled, rows, t); !err.empty()) return err;
        out = t;
        for (size_t i = 0; i < order.size(); ++i) {
            out.hits[order[i]] = t.hits[i];
            out.box_tests[order[i]] = t.box_tests[i];
            out.prim_tests[order[i]] = t.prim_tests[i];
        }
        out.wall_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return {};
    }
    const size_t row = size_t(k - std::begin(kKernels));
    const bool persistent = request.schedule == GpuSchedule::Persistent;
    if (persistent && !persistent_[row]) {
        // Built on first use: the kernel is the one create() compiled, with the pool's main().
        std::string error;
        persistent_[row] = build(std::string(k->defines) + kPersistentDefines, common_,
                                 kernel_.empty() ? k->source : kernel_, k->file, error);
        if (!persistent_[row]) return "persistent kernel: " + error;
    }
    const Program& p = persistent ? *persistent_[row] : *programs_[row];
    out.hits.assign(rays.size(), Hit{});
    out.box_tests.assign(rays.size(), 0);
    out.prim_tests.assign(rays.size(), 0);
    out.timer_seconds = out.dispatch_seconds = 0.0;
    last_rounds_ = 0;
    if (!structure_.empty()) {
        glUseProgram(p.id);
        glUniform1i(p.any, request.any_hit ? 1 : 0);
        glUniform1f(p.far_scale, kSlabFarScale);
        glUniform1ui(p.two, 2u);
        if (const Grid* g = structure_.get<Grid>()) {  // the grid's frame, bit-exact
            glUniform3fv(glGetUniformLocation(p.id, "u_grid_min"), 1, &g->bounds.min[0]);
            glUniform3fv(glGetUniformLocation(p.id, "u_grid_max"), 1, &g->bounds.max[0]);
            glUniform3uiv(glGetUniformLocation(p.id, "u_grid_res"), 1, &g->res[0]);
            glUniform3fv(glGetUniformLocation(p.id, "u_cell_size"), 1, &g->cell_size[0]);
            glUniform3fv(glGetUniformLocation(p.id, "u_inv_cell_size"), 1, &g->inv_cell_size[0]);
        }
        if (const KdTree* kd = structure_.get<KdTree>()) {
            glUniform3fv(glGetUniformLocation(p.id, "u_kd_min"), 1, &kd->bounds.min[0]);
            glUniform3fv(glGetUniformLocation(p.id, "u_kd_max"), 1, &kd->bounds.max[0]);
            glUniform1i(glGetUniformLocation(p.id, "u_has_ropes"), kd->has_ropes() ? 1 : 0);
        }
        for (int b = 0; b < kBufferCount; ++b)
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(b), buffers_[b]);
        std::vector<uint32_t> hits;
        for (size_t first = 0; first < rays.size(); first += kChunk) {
            const size_t n = std::min(kChunk, rays.size() - first);
            stage_chunk(rays.subspan(first, n));
            // One dispatch of `groups` workgroups over `count` rays (or pool entries).
            const auto dispatch = [&](GLuint groups, size_t count) {
                glUniform1ui(p.count, GLuint(count));
                glFinish();  // the uploads are not timed
                const auto dispatched = std::chrono::steady_clock::now();
                glBeginQuery(GL_TIME_ELAPSED, query_);
                glDispatchCompute(groups, 1, 1);
                glEndQuery(GL_TIME_ELAPSED);
                glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
                glFinish();
                out.dispatch_seconds +=
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - dispatched)
                        .count();
                GLuint64 ns = 0;
                glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
                out.timer_seconds += double(ns) * 1e-9;
                hits.resize(n * 4);
                glGetNamedBufferSubData(buffers_[kHits], 0, GLsizeiptr(n * 16), hits.data());
            };
            if (!persistent) {
                dispatch(GLuint((n + 63) / 64), n);
            } else if (std::string err = run_pool(n, request.persistent_groups, hits, dispatch);
                       !err.empty()) {
                return "ray " + std::to_string(first) + " + " + err;
            }
            if (std::string err = take_results(first, n, hits, out); !err.empty()) return err;
        }
        glUseProgram(0);
    }
    out.timer_used = out.timer_seconds > 0.1 * out.dispatch_seconds;
    out.persistent_rounds = last_rounds_;
    out.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return {};
}

}  // namespace accelscope
