#include "render/gpu_sah.h"

#include <algorithm>
#include <chrono>

#include "render/compute_shader.h"
#include "render/gl.h"
#include "render/gpu_task_pool.h"
#include "render/shaders/gpu_sah.glsl.h"
#include "render/shaders/task_pool.glsl.h"

namespace accelscope {

namespace {

constexpr const char* kFile = "render/shaders/gpu_sah.glsl";
constexpr const char* kPoolFile = "render/shaders/task_pool.glsl";
constexpr uint32_t kChunk = 1024;                      // CHUNK of the shader
constexpr uint32_t kSlotWords = 3 * 32 * 13 + 2 * 13;  // SLOT_WORDS
constexpr size_t kTaskBytes = 17 * 4;                  // Task
constexpr uint32_t kBudget = 100;                      // work items per dispatch

enum Pass { kBounds, kInit, kWorkersPass, kPassCount };
constexpr const char* kDefine[kPassCount] = {"PASS_BOUNDS", "PASS_INIT", "PASS_WORKERS"};
enum Binding { kPrims, kGlobals, kIds0, kIds1, kFinal, kTasks, kBins, kOut, kKind, kCount };
constexpr uint32_t kPoolBinding = kCount;  // the pool's three buffers after ours

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

struct GpuSah::Passes {
    uint32_t workers = 1024;  // persistent workgroups: about what the GL runs at once
    GLuint program[kPassCount] = {};
    GLuint buffer[kCount] = {};
    GpuTaskPool pool;
    ~Passes() {
        for (GLuint p : program)
            if (p) glDeleteProgram(p);
        glDeleteBuffers(kCount, buffer);
    }
};

std::unique_ptr<GpuSah> GpuSah::create(std::string& error) {
    std::unique_ptr<GpuSah> g(new GpuSah);
    g->passes_ = std::make_unique<Passes>();
    for (int p = 0; p < kPassCount; ++p) {
        g->passes_->program[p] = compile_compute(
            std::string("#define ") + kDefine[p] + " 1\n" + GpuTaskPool::defines(kPoolBinding),
            {{kPoolFile, shaders::k_task_pool}, {kFile, shaders::k_gpu_sah}}, error);
        if (!g->passes_->program[p]) {
            error = std::string("GPU SAH pass ") + kDefine[p] + ": " + error;
            return nullptr;
        }
    }
    glCreateBuffers(kCount, g->passes_->buffer);
    g->passes_->workers = GpuTaskPool::default_workers();  // more only spin and leave
    return g;
}

GpuSah::~GpuSah() = default;

std::string GpuSah::build(const BuildPrims& prims, const BinnedSahConfig& config, Bvh& out,
                          GpuBuildReport* report, GpuPoolReport* pool, uint32_t capacity) {
    out = Bvh{};
    GpuBuildReport local_report;
    GpuPoolReport local_pool;
    GpuBuildReport& r = report ? *report : local_report;
    GpuPoolReport& pr = pool ? *pool : local_pool;
    r = GpuBuildReport{};
    pr = GpuPoolReport{};
    const size_t n = prims.size();
    if (n == 0) return {};
    if (config.bins < 2 || config.bins > kMaxBins)
        return "bins " + std::to_string(config.bins) + " is outside the GPU build's range [2, " +
               std::to_string(kMaxBins) + "]";
    if (n > GpuLbvh::max_primitives())
        return std::to_string(n) + " triangles are more than one GPU build takes here (" +
               std::to_string(GpuLbvh::max_primitives()) + ")";
    Passes& P = *passes_;
    const GLuint* buf = P.buffer;
    const auto t_up = std::chrono::steady_clock::now();
    glNamedBufferData(buf[kPrims], GLsizeiptr(n * sizeof(Aabb)), prims.boxes.data(),
                      GL_STATIC_DRAW);
    for (Binding b : {kIds0, kIds1, kFinal})
        glNamedBufferData(buf[b], GLsizeiptr(n * 4), nullptr, GL_DYNAMIC_COPY);
    const size_t max_nodes = 2 * n - 1;
    glNamedBufferData(buf[kOut], GLsizeiptr(max_nodes * 32), nullptr, GL_DYNAMIC_READ);
    glNamedBufferData(buf[kKind], GLsizeiptr(max_nodes * 4), nullptr, GL_DYNAMIC_READ);
    glFinish();
    r.upload_seconds = since(t_up);

    const size_t large = 2 * n / kChunk + 2;  // nodes above a chunk: at most 2n / CHUNK
    uint64_t cap = capacity ? capacity : uint64_t(max_nodes + 2 * large + 64);
    uint64_t slots = 2 * large + 8;
    for (int p = 0; p < kPassCount; ++p) {
        const GLuint id = P.program[p];
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_n"), uint32_t(n));
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_bins"), config.bins);
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_max_leaf"), config.max_leaf);
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_min_leaf"), config.min_leaf);
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_max_depth"), config.max_depth);
        glProgramUniform1f(id, glGetUniformLocation(id, "u_kt"), config.cost.kt);
        glProgramUniform1f(id, glGetUniformLocation(id, "u_ki"), config.cost.ki);
    }
    uint32_t nodes = 0;
    double gpu = 0.0;
    for (;;) {  // redone with a larger task buffer when one overflowed
        const GLuint workers = P.program[kWorkersPass];
        P.pool.reset(uint32_t(cap), kPoolBinding);
        P.pool.set_uniforms(workers, kBudget);
        glProgramUniform1ui(workers, glGetUniformLocation(workers, "u_bin_slots"), uint32_t(slots));
        glNamedBufferData(buf[kTasks], GLsizeiptr(cap * kTaskBytes), nullptr, GL_DYNAMIC_COPY);
        glNamedBufferData(buf[kBins], GLsizeiptr(slots * kSlotWords * 4), nullptr, GL_DYNAMIC_COPY);
        uint32_t init[14] = {};
        for (int k = 0; k < 12; ++k) init[2 + k] = (k % 6) < 3 ? 0xffffffffu : 0u;
        glNamedBufferData(buf[kGlobals], sizeof init, init, GL_DYNAMIC_COPY);
        for (int b = 0; b < kCount; ++b) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, buf[b]);
        const auto t0 = std::chrono::steady_clock::now();
        const auto run = [&](Pass p, uint32_t groups) {
            glUseProgram(P.program[p]);
            glDispatchCompute(std::max(groups, 1u), 1, 1);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
            ++r.dispatches;
        };
        run(kBounds, uint32_t((n + kChunk - 1) / kChunk));
        run(kInit, 1);
        if (std::string err = P.pool.drain(workers, P.workers, pr.rounds, r.dispatches);
            !err.empty())
            return err;
        gpu += since(t0);
        glGetNamedBufferSubData(buf[kGlobals], 0, 4, &nodes);
        if (!P.pool.overflowed()) break;
        ++pr.grows;
        if (pr.grows > 16) return "the task pool overflowed 16 times";
        cap *= 2;
        slots *= 2;
    }
    r.gpu_seconds = gpu;  // dispatches to the last counter read (each round waits for the GPU)
    r.timer_used = false;
    const auto t_down = std::chrono::steady_clock::now();
    P.pool.read_trace(pr);
    out.nodes.resize(nodes);
    glGetNamedBufferSubData(buf[kOut], 0, GLsizeiptr(size_t(nodes) * 32), out.nodes.data());
    out.prim_index.resize(n);
    glGetNamedBufferSubData(buf[kFinal], 0, GLsizeiptr(n * 4), out.prim_index.data());
    std::vector<uint32_t> kind(nodes);
    glGetNamedBufferSubData(buf[kKind], 0, GLsizeiptr(size_t(nodes) * 4), kind.data());
    pr.workers = P.workers;
    pr.node_phase.assign(kind.begin(), kind.end());
    out.compute_parents();
    r.download_seconds = since(t_down);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        out = Bvh{};
        return "the GPU SAH build raised GL error " + std::to_string(e);
    }
    return {};
}

}  // namespace accelscope
