#include "render/gpu_dacrt.h"

#include <algorithm>
#include <chrono>

#include "core/geometry/slab_scale.h"
#include "render/compute_shader.h"
#include "render/gl.h"
#include "render/gpu_task_pool.h"
#include "render/shaders/gpu_dacrt.glsl.h"
#include "render/shaders/task_pool.glsl.h"
#include "render/shaders/trace_common.glsl.h"

namespace accelscope {

namespace {

constexpr uint32_t kChunk = 1024;         // CHUNK of the shader
constexpr size_t kCellBytes = 18 * 4;     // Cell
constexpr size_t kGlobalWords = 8;        // before hit_log
constexpr uint32_t kBudget = 100;         // work items per workgroup per dispatch
constexpr uint32_t kMaxBatch = 1u << 18;  // rays per pool run at most
constexpr uint32_t kMinBatch = 256;

enum Pass { kFill, kInit, kWorkersPass, kResolve, kStore, kPassCount };
constexpr const char* kDefine[kPassCount] = {"PASS_FILL", "PASS_INIT", "PASS_WORKERS",
                                             "PASS_RESOLVE", "PASS_STORE"};
// Ours; trace_common.glsl's rays, triangles, hits and counts are at 0, 1, 5 and 6 (counts: our
// atomics write them, at 12 here).
enum Binding : uint32_t { kCells = 2, kRayIds = 3, kTriIds = 4, kBest = 7, kGlobals = 8 };
constexpr uint32_t kPoolBinding = 9, kCountsBinding = 12;
constexpr GLuint kOurs[] = {kCells, kRayIds, kTriIds, kBest, kGlobals};

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

struct GpuDacrt::Passes {
    GLuint program[kPassCount] = {};
    GLuint buffer[16] = {};  // by binding
    GpuTaskPool pool;
    uint32_t workers = 0;
    // The sizes the last run ended with, per ray and per triangle: the next run starts there
    // (a timed repeat is not redone), never below the defaults.
    double rays_per_ray = 24.0, tris_per_tri = 12.0, log_per_ray = 4.0, records_per_ray = 0.25;
    ~Passes() {
        for (GLuint p : program)
            if (p) glDeleteProgram(p);
        for (GLuint b : kOurs) glDeleteBuffers(1, &buffer[b]);
    }
};

std::unique_ptr<GpuDacrt> GpuDacrt::create(std::string& error) {
    std::unique_ptr<GpuDacrt> d(new GpuDacrt);
    d->passes_ = std::make_unique<Passes>();
    Passes& P = *d->passes_;
    for (int p = 0; p < kPassCount; ++p) {
        P.program[p] =
            compile_compute(std::string("#define ") + kDefine[p] + " 1\n#define NO_RAY_MAIN 1\n" +
                                GpuTaskPool::defines(kPoolBinding),
                            {{"render/shaders/trace_common.glsl", shaders::k_trace_common},
                             {"render/shaders/task_pool.glsl", shaders::k_task_pool},
                             {"render/shaders/gpu_dacrt.glsl", shaders::k_gpu_dacrt}},
                            error);
        if (!P.program[p]) {
            error = std::string("GPU DACRT pass ") + kDefine[p] + ": " + error;
            return nullptr;
        }
        glProgramUniform1f(P.program[p], glGetUniformLocation(P.program[p], "u_far_scale"),
                           kSlabFarScale);
    }
    for (GLuint b : kOurs) glCreateBuffers(1, &P.buffer[b]);
    P.workers = GpuTaskPool::default_workers();
    return d;
}

GpuDacrt::~GpuDacrt() = default;

std::string GpuDacrt::trace(uint32_t rays, uint32_t tris, const Aabb& bounds, unsigned counts,
                            GpuDacrtReport& report, uint32_t batch, uint32_t records) {
    report = GpuDacrtReport{};
    if (rays == 0) return {};
    Passes& P = *passes_;
    GLint64 limit = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &limit);
    const uint64_t max_words = uint64_t(limit) / 4;  // ids per id buffer at most
    if (uint64_t(tris) * 3 > max_words)
        return std::to_string(tris) + " triangles are more than DACRT's id buffers hold here (" +
               std::to_string(max_words / 3) + ", GL_MAX_SHADER_STORAGE_BLOCK_SIZE)";
    const auto words = [&](uint64_t want) { return uint32_t(std::min(want, max_words)); };
    batch = std::min(batch ? batch : kMaxBatch, rays);
    // Id slots: a split reserves twice its cell's counts for its halves, so the ids of a batch
    // take a few times its rays and the triangles; more when the cells keep both.
    uint32_t ray_cap = words(uint64_t(double(batch) * P.rays_per_ray) + 3 * kChunk);
    uint32_t tri_cap = words(uint64_t(double(tris) * P.tris_per_tri) + 3 * kChunk);
    uint32_t log_cap = uint32_t(std::min<uint64_t>(uint64_t(double(batch) * P.log_per_ray) + kChunk,
                                                   (max_words - kGlobalWords) / 4));
    if (records == 0)
        records = std::max<uint32_t>(4096, uint32_t(double(batch) * P.records_per_ray));
    glNamedBufferData(P.buffer[kBest], GLsizeiptr(size_t(rays) * 8), nullptr, GL_DYNAMIC_COPY);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBest, P.buffer[kBest]);
    if (counts) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCountsBinding, counts);
    const auto sized = [&](Binding b, uint64_t bytes) {
        glNamedBufferData(P.buffer[b], GLsizeiptr(bytes), nullptr, GL_DYNAMIC_COPY);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, P.buffer[b]);
    };
    const auto set = [&](const char* name, uint32_t v) {
        for (GLuint p : P.program) glProgramUniform1ui(p, glGetUniformLocation(p, name), v);
    };
    for (GLuint p : P.program) {
        glProgramUniform3fv(p, glGetUniformLocation(p, "u_lo"), 1, &bounds.min[0]);
        glProgramUniform3fv(p, glGetUniformLocation(p, "u_hi"), 1, &bounds.max[0]);
        glProgramUniform1i(p, glGetUniformLocation(p, "u_count_rays"), counts ? 1 : 0);
    }
    set("u_tris", tris);
    const auto run = [&](Pass p, uint64_t threads) {
        glUseProgram(P.program[p]);
        glDispatchCompute(GLuint(std::max<uint64_t>((threads + 63) / 64, 1)), 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        ++report.dispatches;
    };
    bool resize = true;
    for (uint32_t first = 0; first < rays;) {
        const uint32_t n = std::min(batch, rays - first);
        if (resize) {
            sized(kRayIds, uint64_t(ray_cap) * 4);
            sized(kTriIds, uint64_t(tri_cap) * 4);
            sized(kGlobals, (kGlobalWords + uint64_t(log_cap) * 4) * 4);
            sized(kCells, uint64_t(records) * kCellBytes);
            set("u_ray_capacity", ray_cap);
            set("u_tri_capacity", tri_cap);
            set("u_log_capacity", log_cap);
            resize = false;
        }
        const auto t0 = std::chrono::steady_clock::now();
        const uint32_t zero = 0;
        glClearNamedBufferSubData(P.buffer[kGlobals], GL_R32UI, 0, kGlobalWords * 4, GL_RED_INTEGER,
                                  GL_UNSIGNED_INT, &zero);
        P.pool.reset(records, kPoolBinding);
        P.pool.set_uniforms(P.program[kWorkersPass], kBudget);
        P.pool.set_uniforms(P.program[kInit], kBudget);  // the root is pushed there
        set("u_first", first);
        set("u_rays", n);
        run(kFill, std::max(n, tris));
        run(kInit, 1);
        if (std::string err =
                P.pool.drain(P.program[kWorkersPass], P.workers, report.rounds, report.dispatches);
            !err.empty())
            return "DACRT: " + err;
        uint32_t g[kGlobalWords] = {};
        glGetNamedBufferSubData(P.buffer[kGlobals], 0, sizeof g, g);
        const bool ids_full = g[3] != 0, records_full = P.pool.overflowed();
        if (ids_full || records_full) {  // redo the batch larger, or with fewer rays
            ++report.grows;
            if (report.grows > 24) return "DACRT: its buffers overflowed 24 times";
            bool halve = false;
            const auto grow = [&](uint32_t& cap, uint64_t used, uint64_t most) {
                if (used <= cap) return;
                if (cap >= most) halve = true;
                cap = uint32_t(std::min<uint64_t>(uint64_t(cap) * 2, most));
            };
            if (records_full) records *= 2;
            grow(ray_cap, g[0], max_words);
            grow(tri_cap, g[1], max_words);
            grow(log_cap, g[2], (max_words - kGlobalWords) / 4);
            if (halve) {
                if (batch <= kMinBatch)
                    return "DACRT: " + std::to_string(batch) +
                           " rays at once need more ids than the GPU's buffers hold";
                batch /= 2;
            }
            resize = true;
            continue;
        }
        set("u_logged", std::min(g[2], log_cap));
        run(kResolve, std::min(g[2], log_cap));
        run(kStore, n);
        glFinish();
        report.gpu_seconds += since(t0);
        report.tasks += P.pool.tasks();
        report.box_tests += uint64_t(g[4]) | uint64_t(g[5]) << 32;
        report.prim_tests += uint64_t(g[6]) | uint64_t(g[7]) << 32;
        report.id_slots = std::max<uint64_t>(report.id_slots, uint64_t(g[0]) + g[1]);
        ++report.batches;
        first += n;
    }
    P.rays_per_ray = std::max(P.rays_per_ray, double(ray_cap) / double(batch));
    P.tris_per_tri = std::max(P.tris_per_tri, double(tri_cap) / std::max(1.0, double(tris)));
    P.log_per_ray = std::max(P.log_per_ray, double(log_cap) / double(batch));
    P.records_per_ray = std::max(P.records_per_ray, double(records) / double(batch));
    P.pool.read_trace(report.pool);
    report.pool.rounds = report.rounds;
    report.pool.workers = P.workers;
    report.batch_rays = batch;
    glUseProgram(0);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
        return "DACRT raised GL error " + std::to_string(e);
    return {};
}

}  // namespace accelscope
