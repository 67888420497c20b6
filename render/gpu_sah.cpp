#include "render/gpu_sah.h"

#include <algorithm>
#include <chrono>

#include "render/compute_shader.h"
#include "render/gl.h"
#include "render/shaders/gpu_task_pool.glsl.h"

namespace accelscope {

namespace {

constexpr const char* kFile = "render/shaders/gpu_task_pool.glsl";
constexpr uint32_t kChunk = 1024;                        // CHUNK of the shader
constexpr uint32_t kSlotWords = 3 * 32 * 13 + 2 * 13;    // SLOT_WORDS
constexpr size_t kTaskBytes = 21 * 4, kTraceBytes = 16;  // Task, uvec4
constexpr uint32_t kWorkers = 1024, kBudget = 100;       // workgroups, items per dispatch
constexpr uint32_t kStallRounds = 2000;  // rounds without any counter moving: a bug, not a build

enum Pass { kBounds, kInit, kWorkersPass, kPassCount };
constexpr const char* kDefine[kPassCount] = {"PASS_BOUNDS", "PASS_INIT", "PASS_WORKERS"};
enum Binding { kPrims, kGlobals, kIds0, kIds1, kFinal, kTasks, kBins, kOut, kTrace, kKind, kCount };

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

struct GpuSah::Passes {
    uint32_t workers = 1024;  // persistent workgroups: about what the GL runs at once
    GLuint program[kPassCount] = {};
    GLuint buffer[kCount] = {};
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
        g->passes_->program[p] = compile_compute(std::string("#define ") + kDefine[p] + " 1\n", "",
                                                 kFile, shaders::k_gpu_task_pool, kFile, error);
        if (!g->passes_->program[p]) {
            error = std::string("GPU SAH pass ") + kDefine[p] + ": " + error;
            return nullptr;
        }
    }
    glCreateBuffers(kCount, g->passes_->buffer);
    // Workers beyond what runs at once only spin and leave: on llvmpipe a few run at once (one
    // per thread), on a large GPU about a thousand groups of 64 (an H100: 132 SMs x 8).
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer && std::string(renderer).find("llvmpipe") != std::string::npos)
        g->passes_->workers = 16;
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
    const Passes& P = *passes_;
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
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_budget"), kBudget);
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_bins"), config.bins);
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_max_leaf"), config.max_leaf);
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_min_leaf"), config.min_leaf);
        glProgramUniform1ui(id, glGetUniformLocation(id, "u_max_depth"), config.max_depth);
        glProgramUniform1f(id, glGetUniformLocation(id, "u_kt"), config.cost.kt);
        glProgramUniform1f(id, glGetUniformLocation(id, "u_ki"), config.cost.ki);
    }
    uint32_t g[20] = {};
    double gpu = 0.0;
    for (;;) {  // redone with a larger task buffer when one overflowed
        const GLuint workers = P.program[kWorkersPass];
        glProgramUniform1ui(workers, glGetUniformLocation(workers, "u_capacity"), uint32_t(cap));
        glProgramUniform1ui(workers, glGetUniformLocation(workers, "u_bin_slots"), uint32_t(slots));
        glNamedBufferData(buf[kTasks], GLsizeiptr(cap * kTaskBytes), nullptr, GL_DYNAMIC_COPY);
        const uint32_t zero = 0;
        glClearNamedBufferData(buf[kTasks], GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
        glNamedBufferData(buf[kTrace], GLsizeiptr(cap * kTraceBytes), nullptr, GL_DYNAMIC_READ);
        glNamedBufferData(buf[kBins], GLsizeiptr(slots * kSlotWords * 4), nullptr, GL_DYNAMIC_COPY);
        uint32_t init[20] = {};
        for (int k = 0; k < 12; ++k) init[8 + k] = (k % 6) < 3 ? 0xffffffffu : 0u;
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
        uint32_t last[4] = {~0u, ~0u, ~0u, ~0u};
        uint32_t stalled = 0;
        for (;;) {
            run(kWorkersPass, P.workers);
            ++pr.rounds;
            glGetNamedBufferSubData(buf[kGlobals], 0, sizeof g, g);
            const uint32_t head = g[0], tail = g[1], active = g[2];
            if (active == 0 && head >= std::min<uint64_t>(tail, cap)) break;
            const uint32_t now[4] = {g[0], g[1], g[2], g[3]};
            stalled = std::equal(now, now + 4, last) ? stalled + 1 : 0;
            std::copy(now, now + 4, last);
            if (stalled > kStallRounds)
                return "the task pool stopped making progress (head " + std::to_string(head) +
                       ", tail " + std::to_string(tail) + ", active " + std::to_string(active) +
                       ")";
        }
        gpu += since(t0);
        if (g[5] == 0) break;  // no overflow
        ++pr.grows;
        if (pr.grows > 16) return "the task pool overflowed 16 times";
        cap *= 2;
        slots *= 2;
    }
    r.gpu_seconds = gpu;  // dispatches to the last counter read (each round waits for the GPU)
    r.timer_used = false;
    const auto t_down = std::chrono::steady_clock::now();
    const uint32_t nodes = g[3];
    pr.tasks = uint32_t(std::min<uint64_t>(g[1], cap));
    out.nodes.resize(nodes);
    glGetNamedBufferSubData(buf[kOut], 0, GLsizeiptr(size_t(nodes) * 32), out.nodes.data());
    out.prim_index.resize(n);
    glGetNamedBufferSubData(buf[kFinal], 0, GLsizeiptr(n * 4), out.prim_index.data());
    std::vector<uint32_t> trace(size_t(pr.tasks) * 4), kind(nodes);
    glGetNamedBufferSubData(buf[kTrace], 0, GLsizeiptr(trace.size() * 4), trace.data());
    glGetNamedBufferSubData(buf[kKind], 0, GLsizeiptr(size_t(nodes) * 4), kind.data());
    pr.workers = P.workers;
    pr.sequence.resize(pr.tasks);
    pr.workgroup.resize(pr.tasks);
    pr.phase.resize(pr.tasks);
    for (size_t i = 0; i < pr.tasks; ++i) {
        pr.sequence[i] = trace[4 * i];
        pr.workgroup[i] = trace[4 * i + 1];
        pr.phase[i] = uint8_t(trace[4 * i + 2]);
    }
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
