#pragma once
// The instruction sets the SIMD kernels are written for, detected at run time (never assumed at
// compile time: the build is the portable x86-64 baseline), and the one in use, which --isa
// forces (docs/architecture.md "SIMD kernels").
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace accelscope {

enum class Isa : uint8_t { Scalar, Sse42, Avx2, Avx512 };

const char* isa_name(Isa isa);  // "scalar", "sse4.2", "avx2", "avx512"
std::optional<Isa> parse_isa(std::string_view name);
std::string isa_names();      // "scalar, sse4.2, avx2, avx512"
bool isa_supported(Isa isa);  // this CPU (and OS) can run it
Isa best_isa();               // the widest supported
// The ISA the kernels use: best_isa() unless forced. Forcing an unsupported ISA is refused
// with a message naming what the CPU has.
Isa active_isa();
std::string force_isa(std::optional<Isa> isa);  // empty: done; nullopt: back to auto
std::optional<Isa> forced_isa();                // nullopt: auto

}  // namespace accelscope
