# cmake -DIN=shader.glsl -DOUT=shader.glsl.h -DNAME=k_shader -P embed_glsl.cmake
# Wraps a GLSL file in a C++ raw string literal so the program needs no shader files at run time.
file(READ ${IN} source)
get_filename_component(file_name ${IN} NAME)
file(WRITE ${OUT}
  "#pragma once\n// Generated from render/shaders/${file_name} by render/embed_glsl.cmake: edit the .glsl.\n"
  "namespace accelscope::shaders {\ninline constexpr const char ${NAME}[] = R\"glsl(${source})glsl\";\n}\n")
