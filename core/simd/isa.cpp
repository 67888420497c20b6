#include "core/simd/isa.h"

#include <atomic>

namespace accelscope {

namespace {

constexpr const char* kNames[] = {"scalar", "sse4.2", "avx2", "avx512"};
std::atomic<int> g_forced{-1};

}  // namespace

const char* isa_name(Isa isa) { return kNames[size_t(isa)]; }

std::optional<Isa> parse_isa(std::string_view name) {
    for (size_t i = 0; i < std::size(kNames); ++i)
        if (name == kNames[i]) return Isa(i);
    return std::nullopt;
}

std::string isa_names() {
    std::string s;
    for (const char* n : kNames) {
        if (!s.empty()) s += ", ";
        s += n;
    }
    return s;
}

// __builtin_cpu_supports checks the CPUID bits and, for AVX and AVX-512, that the OS saves the
// wider registers (XGETBV), as GCC's documentation states.
bool isa_supported(Isa isa) {
    switch (isa) {
        case Isa::Scalar:
            return true;
        case Isa::Sse42:
            return __builtin_cpu_supports("sse4.2");
        case Isa::Avx2:
            return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
        case Isa::Avx512:
            return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                   __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
    }
    return false;
}

Isa best_isa() {
    static const Isa best = [] {
        for (Isa i : {Isa::Avx512, Isa::Avx2, Isa::Sse42})
            if (isa_supported(i)) return i;
        return Isa::Scalar;
    }();
    return best;
}

Isa active_isa() {
    const int f = g_forced.load(std::memory_order_relaxed);
    return f < 0 ? best_isa() : Isa(f);
}

std::optional<Isa> forced_isa() {
    const int f = g_forced.load(std::memory_order_relaxed);
    return f < 0 ? std::nullopt : std::optional<Isa>(Isa(f));
}

std::string force_isa(std::optional<Isa> isa) {
    if (isa && !isa_supported(*isa)) {
        std::string have;
        for (Isa i : {Isa::Sse42, Isa::Avx2, Isa::Avx512})
            if (isa_supported(i)) have += std::string(have.empty() ? "" : ", ") + isa_name(i);
        return std::string(isa_name(*isa)) + " is not supported by this CPU (it has: scalar" +
               (have.empty() ? "" : ", ") + have + ")";
    }
    g_forced.store(isa ? int(*isa) : -1, std::memory_order_relaxed);
    return {};
}

}  // namespace accelscope
