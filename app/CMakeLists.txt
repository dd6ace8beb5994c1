find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

# The headless EGL context, shared by the snapshot mode and the UI benchmark.
add_library(gwheadless STATIC headless_context.cpp)
target_include_directories(gwheadless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gwheadless PUBLIC gwviewer OpenGL::EGL)

add_executable(gwdebug
  main.cpp
  cmd_generate.cpp
  bench_planner.cpp
  cmd_bench.cpp
  cmd_check.cpp
  cmd_eval.cpp
  planner_options.cpp
  cmd_import.cpp
  importers.cpp
  scenarionet_importer.cpp
  progress_bar.cpp
  cmd_info.cpp
  training_history.cpp
  inference_options.cpp
  snapshot.cpp
  view_options.cpp
  window.cpp
)
# The build's absolute paths, in one file of their own (see build_paths.hpp).
add_library(gwpaths STATIC build_paths.cpp)
target_compile_definitions(gwpaths PRIVATE GW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
                           GW_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python" GW_PYTHON="${GW_PYTHON}")
target_link_libraries(gwdebug PRIVATE gwcore gwscenegen gwviewer gwheadless gwpaths CLI11::CLI11
                      glfw)
# CLI11 is header-only and costs more to compile than the code that registers the options: one
# translation unit for the command-line files compiles it once.
gw_unity(gwdebug 0)
# At -O3 like the libraries: at -O1 GCC 12 warns falsely inside the AVX-512 intrinsics that the
# app's Eigen code inlines.
