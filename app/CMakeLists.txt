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
  bench_score.cpp
  cmd_bench.cpp
  cmd_check.cpp
  cmd_docs.cpp
  cmd_eval.cpp
  cmd_simulate.cpp
  planner_options.cpp
  cmd_import.cpp
  importers.cpp
  scenarionet_importer.cpp
  progress_bar.cpp
  terminal_escaping.cpp
  cmd_info.cpp
  training_history.cpp
  inference_options.cpp
  snapshot.cpp
  view_options.cpp
  window.cpp
)
# The build's absolute paths and version, in one file of their own (see build_paths.hpp).
set(GW_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp)
add_custom_target(gwversion
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                          -DVERSION=${PROJECT_VERSION} -DOUTPUT=${GW_VERSION_HEADER}
                          -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
                  BYPRODUCTS ${GW_VERSION_HEADER}
                  COMMENT "version.hpp from git")
add_library(gwpaths STATIC build_paths.cpp)
add_dependencies(gwpaths gwversion)
target_include_directories(gwpaths PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(gwpaths PRIVATE GW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GW_PYTHON="${GW_PYTHON}")
target_link_libraries(gwdebug PRIVATE gwcore gwscenegen gwviewer gwheadless gwpaths CLI11::CLI11
                      glfw)
# CLI11 is header-only and costs more to compile than the code that registers the options: one
# translation unit for the command-line files compiles it once.
gw_unity(gwdebug 0)
# The sanitizer tree: the app is option parsing and printing around the core library (which stays
# at -O1 there); -O0 halves its compile time.
if(GW_SANITIZE)
  target_compile_options(gwdebug PRIVATE -O0)
  target_compile_options(gwheadless PRIVATE -O0)
endif()
# At -O3 like the libraries: at -O1 GCC 12 warns falsely inside the AVX-512 intrinsics that the
# app's Eigen code inlines.

# cmake --install: PREFIX/bin/gwdebug and its data in PREFIX/share/gwdebug (build_paths.cpp finds
# it there from the executable's own path).
install(TARGETS gwdebug RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/meshes DESTINATION share/gwdebug/assets)
install(FILES ${PROJECT_SOURCE_DIR}/assets/models/graphworld-demo.safetensors
        DESTINATION share/gwdebug/assets/models)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/gwscene ${PROJECT_SOURCE_DIR}/python/gwimport
                  ${PROJECT_SOURCE_DIR}/python/graphworld
        DESTINATION share/gwdebug/python FILES_MATCHING PATTERN "*.py" PATTERN "*.json"
        PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/builtin DESTINATION share/gwdebug/scenes
        FILES_MATCHING PATTERN "*.gwscene.*")
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION share/doc/gwdebug)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION share/doc/gwdebug/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
