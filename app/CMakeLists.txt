# app: the accelscope executable: the command line (cli/) and the explorer (explorer/, `view`).
file(GLOB_RECURSE APP_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_LIB_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(accelscope_app STATIC ${APP_LIB_SOURCES})
target_link_libraries(accelscope_app PUBLIC accelscope_core accelscope_assets accelscope_ui
  CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::STB)
if(GIF_FOUND)
  target_link_libraries(accelscope_app PUBLIC GIF::GIF)
  target_compile_definitions(accelscope_app PUBLIC ACCELSCOPE_HAVE_GIF=1)
endif()
target_compile_options(accelscope_app PRIVATE ${ACCELSCOPE_WARNINGS})
if(TARGET embree)
  target_link_libraries(accelscope_app PUBLIC embree)
  target_compile_definitions(accelscope_app PUBLIC ACCELSCOPE_HAVE_EMBREE=1)
endif()

add_executable(accelscope main.cpp)
target_link_libraries(accelscope PRIVATE accelscope_app)
target_compile_options(accelscope PRIVATE ${ACCELSCOPE_WARNINGS})
