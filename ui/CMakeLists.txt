# ui: Dear ImGui panels that read and edit the explorer state. Depends on core and render.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(accelscope_ui STATIC ${UI_SOURCES})
target_link_libraries(accelscope_ui PUBLIC accelscope_render PkgConfig::IMGUI)
target_compile_options(accelscope_ui PRIVATE ${ACCELSCOPE_WARNINGS})
