# core: the algorithms. C++20 + GLM + oneTBB only (no GL, no ImGui, no file formats).
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(accelscope_core STATIC ${CORE_SOURCES})
target_include_directories(accelscope_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(accelscope_core PUBLIC glm::glm TBB::tbb)
target_compile_options(accelscope_core PRIVATE ${ACCELSCOPE_WARNINGS})
