# assets: loading and making scenes (glTF via tinygltf, OBJ/PLY/OFF/STL via OpenMesh, procedural).
file(GLOB_RECURSE ASSETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(accelscope_assets STATIC ${ASSETS_SOURCES})
target_link_libraries(accelscope_assets PUBLIC accelscope_core
  PRIVATE TinyGLTF::TinyGLTF OpenMeshCore OpenMeshTools PkgConfig::STB)
target_compile_options(accelscope_assets PRIVATE ${ACCELSCOPE_WARNINGS})
