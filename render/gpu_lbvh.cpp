#include "render/gpu_lbvh.h"

#include <algorithm>
#include <chrono>

#include "render/compute_shader.h"
#include "render/gl.h"
#include "render/shaders/gpu_lbvh.glsl.h"

namespace accelscope {

namespace {

constexpr const char* kFile = "render/shaders/gpu_lbvh.glsl";
constexpr uint32_t kSortBlock = 1024;  // SORT_BLOCK of the shader
constexpr uint32_t kMortonBits = 30;

enum Pass {
    kBounds,
    kMorton,
    kSortCount,
    kSortScan,
    kSortScatter,
    kTree,
    kDepth,
    kBottomUp,
    kLayout,
    kPassCount
};
constexpr const char* kPassDefine[kPassCount] = {
    "PASS_BOUNDS", "PASS_MORTON", "PASS_SORT_COUNT", "PASS_SORT_SCAN", "PASS_SORT_SCATTER",
    "PASS_TREE",   "PASS_DEPTH",  "PASS_BOTTOM_UP",  "PASS_LAYOUT"};

// The shader's bindings.
enum Binding {
    kPrims,
    kGlobals,
    kKeysA,
    kIdsA,
    kKeysB,
    kIdsB,
    kBlocks,
    kRadix,
    kRadixBoxes,
    kFlags,
    kLeafParents,
    kOut,
    kBindingCount
};

constexpr size_t kRadixNodeBytes = 32, kBoxBytes = 24, kOutBytes = 32;

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

uint32_t groups(size_t n, uint32_t size) { return uint32_t((n + size - 1) / size); }

}  // namespace

struct GpuLbvh::Passes {
    GLuint program[kPassCount] = {};
    GLuint buffer[kBindingCount] = {};
    GLuint query = 0;
    ~Passes() {
        for (GLuint p : program)
            if (p) glDeleteProgram(p);
        glDeleteBuffers(kBindingCount, buffer);
        if (query) glDeleteQueries(1, &query);
    }
    void set(Pass p, const char* name, uint32_t v) const {
        glProgramUniform1ui(program[p], glGetUniformLocation(program[p], name), v);
    }
};

std::unique_ptr<GpuLbvh> GpuLbvh::create(std::string& error) {
    std::unique_ptr<GpuLbvh> g(new GpuLbvh);
    g->passes_ = std::make_unique<Passes>();
    for (int p = 0; p < kPassCount; ++p) {
        const std::string defines = std::string("#define ") + kPassDefine[p] + " 1\n";
        g->passes_->program[p] =
            compile_compute(defines, "", kFile, shaders::k_gpu_lbvh, kFile, error);
        if (!g->passes_->program[p]) {
            error = std::string("GPU LBVH pass ") + kPassDefine[p] + ": " + error;
            return nullptr;
        }
    }
    glCreateBuffers(kBindingCount, g->passes_->buffer);
    glCreateQueries(GL_TIME_ELAPSED, 1, &g->passes_->query);
    return g;
}

GpuLbvh::~GpuLbvh() = default;

uint64_t GpuLbvh::max_primitives() {
    GLint64 limit = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &limit);
    // The output's 2n - 1 nodes of 32 bytes are the largest block (the radix nodes: n - 1).
    return uint64_t(std::max<GLint64>(limit, 0)) / (2 * kOutBytes);
}

std::string GpuLbvh::build(const BuildPrims& prims, const TopDownConfig& config, Bvh& out,
                           GpuBuildReport* report, bool keep_keys) {
    out = Bvh{};
    GpuBuildReport local;
    GpuBuildReport& r = report ? *report : local;
    r = GpuBuildReport{};
    const size_t n = prims.size();
    if (n == 0) return {};
    if (n > max_primitives() || n >= (size_t(1) << 31))
        return "the GPU LBVH's " + std::to_string(2 * n - 1) + " output nodes (" +
               std::to_string((2 * n - 1) * kOutBytes) +
               " bytes) exceed GL_MAX_SHADER_STORAGE_BLOCK_SIZE (" +
               std::to_string(max_primitives() * 2 * kOutBytes) + ")";
    const Passes& P = *passes_;
    const GLuint* buf = P.buffer;
    auto t0 = std::chrono::steady_clock::now();
    static_assert(sizeof(Aabb) == kBoxBytes, "the shader's Box is two vec3 of floats");
    glNamedBufferData(buf[kPrims], GLsizeiptr(n * kBoxBytes), prims.boxes.data(), GL_STATIC_DRAW);
    const uint32_t init[8] = {0xffffffffu, 0xffffffffu, 0xffffffffu, 0, 0, 0, 0, 0};
    glNamedBufferData(buf[kGlobals], sizeof init, init, GL_DYNAMIC_COPY);
    for (Binding b : {kKeysA, kIdsA, kKeysB, kIdsB})
        glNamedBufferData(buf[b], GLsizeiptr(n * 4), nullptr, GL_DYNAMIC_COPY);
    const size_t blocks = (n + kSortBlock - 1) / kSortBlock;
    glNamedBufferData(buf[kBlocks], GLsizeiptr(blocks * 4), nullptr, GL_DYNAMIC_COPY);
    const size_t inner = std::max<size_t>(n - 1, 1);
    glNamedBufferData(buf[kRadix], GLsizeiptr(inner * kRadixNodeBytes), nullptr, GL_DYNAMIC_COPY);
    glNamedBufferData(buf[kRadixBoxes], GLsizeiptr(inner * kBoxBytes), nullptr, GL_DYNAMIC_COPY);
    glNamedBufferData(buf[kFlags], GLsizeiptr(inner * 4), nullptr, GL_DYNAMIC_COPY);
    glNamedBufferData(buf[kLeafParents], GLsizeiptr(n * 4), nullptr, GL_DYNAMIC_COPY);
    glNamedBufferData(buf[kOut], GLsizeiptr((2 * n - 1) * kOutBytes), nullptr, GL_DYNAMIC_READ);
    for (int b = 0; b < kBindingCount; ++b) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, buf[b]);
    glFinish();
    r.upload_seconds = seconds_since(t0);

    // Every pass reads what the one before wrote.
    const auto run = [&](Pass p, uint32_t group_count) {
        glUseProgram(P.program[p]);
        glDispatchCompute(std::max(group_count, 1u), 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        ++r.dispatches;
    };
    const auto bind_sorted = [&](bool a_is_input) {  // keys and ids in, the other pair out
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kKeysA, buf[a_is_input ? kKeysA : kKeysB]);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kIdsA, buf[a_is_input ? kIdsA : kIdsB]);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kKeysB, buf[a_is_input ? kKeysB : kKeysA]);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kIdsB, buf[a_is_input ? kIdsB : kIdsA]);
    };
    for (int p = 0; p < kPassCount; ++p) {
        P.set(Pass(p), "u_n", uint32_t(n));
        P.set(Pass(p), "u_blocks", uint32_t(blocks));
        P.set(Pass(p), "u_max_leaf", config.max_leaf);
        P.set(Pass(p), "u_max_depth", config.max_depth);
    }
    t0 = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, P.query);
    run(kBounds, groups(n, 256));
    bind_sorted(true);  // the codes go to the B pair, where the first sort pass reads them
    run(kMorton, groups(n, 256));
    bool in_a = false;
    for (uint32_t bit = 0; bit < kMortonBits; ++bit) {
        bind_sorted(in_a);
        for (Pass p : {kSortCount, kSortScan, kSortScatter}) P.set(p, "u_bit", bit);
        run(kSortCount, uint32_t(blocks));
        run(kSortScan, 1);
        run(kSortScatter, uint32_t(blocks));
        in_a = !in_a;
    }
    bind_sorted(in_a);  // the sorted keys and ids at bindings 2 and 3
    if (n > 1) {
        run(kTree, groups(n - 1, 256));
        run(kDepth, groups(n - 1, 256));
        run(kBottomUp, groups(n, 256));
        run(kLayout, groups(2 * n - 1, 256));
    }
    glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    const double dispatch = seconds_since(t0);
    GLuint64 ns = 0;
    glGetQueryObjectui64v(P.query, GL_QUERY_RESULT, &ns);
    r.timer_used = double(ns) * 1e-9 > 0.1 * dispatch;
    r.gpu_seconds = r.timer_used ? double(ns) * 1e-9 : dispatch;

    t0 = std::chrono::steady_clock::now();
    const GLuint ids = buf[in_a ? kIdsA : kIdsB];
    out.prim_index.resize(n);
    glGetNamedBufferSubData(ids, 0, GLsizeiptr(n * 4), out.prim_index.data());
    if (n == 1) {
        out.nodes.push_back(BvhNode::make_leaf(prims.boxes[0], 0, 1));
    } else {
        uint32_t globals[8] = {};
        glGetNamedBufferSubData(buf[kGlobals], 0, sizeof globals, globals);
        const size_t count = 2 * size_t(globals[6]) + 1;  // the emitting inner nodes' pairs
        out.nodes.resize(count);
        glGetNamedBufferSubData(buf[kOut], 0, GLsizeiptr(count * kOutBytes), out.nodes.data());
    }
    if (keep_keys) {
        std::vector<uint32_t> codes(n);
        glGetNamedBufferSubData(buf[in_a ? kKeysA : kKeysB], 0, GLsizeiptr(n * 4), codes.data());
        r.keys.resize(n);
        for (size_t i = 0; i < n; ++i)
            r.keys[i] = uint64_t(codes[i]) << 32 | uint64_t(out.prim_index[i]);
    }
    out.compute_parents();
    r.download_seconds = seconds_since(t0);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        out = Bvh{};
        return "the GPU LBVH build raised GL error " + std::to_string(e);
    }
    return {};
}

}  // namespace accelscope
