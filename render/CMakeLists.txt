# render: OpenGL 4.5 (4.3 minimum) drawing of scenes and structures. Depends on core only.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

# Each shaders/NAME.glsl becomes generated/render/shaders/NAME.glsl.h at build time (not at
# configure time), so editing a shader rebuilds exactly what includes it.
set(SHADER_HEADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(GLOB SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
set(SHADER_HEADERS)
foreach(glsl ${SHADER_SOURCES})
  get_filename_component(stem ${glsl} NAME_WE)
  set(header ${SHADER_HEADER_DIR}/render/shaders/${stem}.glsl.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DIN=${glsl} -DOUT=${header} -DNAME=k_${stem}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_glsl.cmake
    DEPENDS ${glsl} ${CMAKE_CURRENT_SOURCE_DIR}/embed_glsl.cmake
    COMMENT "Embedding shader ${stem}.glsl")
  list(APPEND SHADER_HEADERS ${header})
endforeach()

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(accelscope_render STATIC ${RENDER_SOURCES} ${SHADER_HEADERS})
target_include_directories(accelscope_render PRIVATE ${SHADER_HEADER_DIR})
target_link_libraries(accelscope_render PUBLIC accelscope_core PkgConfig::EPOXY glfw
  OpenGL::OpenGL OpenGL::EGL)
target_compile_options(accelscope_render PRIVATE ${ACCELSCOPE_WARNINGS})
