#include "render/gpu_task_pool.h"

#include <algorithm>
#include <string>

#include "render/gl.h"

namespace accelscope {

namespace {

enum { kCounters, kRecords, kTrace };
constexpr size_t kCounterWords = 6;  // head, tail, active_tasks, pool_overflow, pops, done_flag
constexpr size_t kRecordBytes = 5 * 4, kTraceBytes = 16;  // PoolRecord, uvec4
constexpr uint32_t kStallRounds = 2000;                   // rounds without any counter moving

}  // namespace

GpuTaskPool::GpuTaskPool() { glCreateBuffers(3, buffers_); }

GpuTaskPool::~GpuTaskPool() { glDeleteBuffers(3, buffers_); }

std::string GpuTaskPool::defines(uint32_t first_binding) {
    return "#define WG 64\n#define POOL_BINDING " + std::to_string(first_binding) + "\n";
}

uint32_t GpuTaskPool::default_workers() {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer && std::string(renderer).find("llvmpipe") != std::string::npos) return 16;
    return 1024;
}

void GpuTaskPool::reset(uint32_t capacity, uint32_t first_binding) {
    capacity_ = capacity;
    const uint32_t zero = 0, counters[kCounterWords] = {};
    glNamedBufferData(buffers_[kCounters], sizeof counters, counters, GL_DYNAMIC_COPY);
    glNamedBufferData(buffers_[kRecords], GLsizeiptr(size_t(capacity) * kRecordBytes), nullptr,
                      GL_DYNAMIC_COPY);
    glClearNamedBufferData(buffers_[kRecords], GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glNamedBufferData(buffers_[kTrace], GLsizeiptr(size_t(capacity) * kTraceBytes), nullptr,
                      GL_DYNAMIC_READ);
    for (int b = 0; b < 3; ++b)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, first_binding + b, buffers_[b]);
}

void GpuTaskPool::set_uniforms(unsigned program, uint32_t budget) const {
    glProgramUniform1ui(program, glGetUniformLocation(program, "u_capacity"), capacity_);
    glProgramUniform1ui(program, glGetUniformLocation(program, "u_budget"), budget);
}

std::string GpuTaskPool::drain(unsigned program, uint32_t workers, uint32_t& rounds,
                               uint32_t& dispatches) {
    uint32_t last[kCounterWords] = {~0u, ~0u, ~0u, ~0u, ~0u, ~0u}, now[kCounterWords] = {};
    uint32_t stalled = 0;
    glUseProgram(program);
    for (;;) {
        glDispatchCompute(std::max(workers, 1u), 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        ++dispatches;
        ++rounds;
        glGetNamedBufferSubData(buffers_[kCounters], 0, sizeof now, now);
        const uint32_t head = now[0], tail = now[1], active = now[2];
        // Children are pushed before their parent retires: no task active, none will come.
        if (active == 0) return {};
        stalled = std::equal(now, now + kCounterWords, last) ? stalled + 1 : 0;
        std::copy(now, now + kCounterWords, last);
        if (stalled > kStallRounds)
            return "the task pool stopped making progress (head " + std::to_string(head) +
                   ", tail " + std::to_string(tail) + ", active " + std::to_string(active) + ")";
    }
}

bool GpuTaskPool::overflowed() const {
    uint32_t flag = 0;
    glGetNamedBufferSubData(buffers_[kCounters], 3 * 4, 4, &flag);
    return flag != 0;
}

uint32_t GpuTaskPool::tasks() const {
    uint32_t tail = 0;
    glGetNamedBufferSubData(buffers_[kCounters], 4, 4, &tail);
    return std::min(tail, capacity_);
}

void GpuTaskPool::read_trace(GpuPoolLog& log) const {
    const uint32_t n = tasks();
    std::vector<uint32_t> trace(size_t(n) * 4);
    glGetNamedBufferSubData(buffers_[kTrace], 0, GLsizeiptr(trace.size() * 4), trace.data());
    log.tasks = n;
    log.sequence.resize(n);
    log.workgroup.resize(n);
    log.phase.resize(n);
    for (size_t i = 0; i < n; ++i) {
        log.sequence[i] = trace[4 * i];
        log.workgroup[i] = trace[4 * i + 1];
        log.phase[i] = uint8_t(trace[4 * i + 2]);
    }
}

}  // namespace accelscope
