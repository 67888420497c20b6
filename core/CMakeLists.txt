# core: the algorithms. C++20 + GLM + oneTBB only (no GL, no ImGui, no file formats).
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(accelscope_core STATIC ${CORE_SOURCES})
target_include_directories(accelscope_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(accelscope_core PUBLIC glm::glm TBB::tbb)
target_compile_options(accelscope_core PRIVATE ${ACCELSCOPE_WARNINGS})

# The SIMD kernels, one file per instruction set, chosen at run time (core/simd/isa.h); the rest
# of the project is built for the portable baseline. -ffp-contract=off: the kernels must round
# like the scalar watertight test, so no multiply-add may be fused.
set_source_files_properties(wide/simd/kernel_sse42.cpp PROPERTIES
  COMPILE_OPTIONS "-msse4.2;-ffp-contract=off")
set_source_files_properties(wide/simd/kernel_avx2.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
# GCC 12's avx512fintrin.h trips -Wmaybe-uninitialized on its own _mm512_undefined_ps()
# pass-through operands (GCC bug 105593): silenced for this file only.
set_source_files_properties(wide/simd/kernel_avx512.cpp PROPERTIES
  COMPILE_OPTIONS
  "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mavx2;-mfma;-ffp-contract=off;-Wno-maybe-uninitialized")
