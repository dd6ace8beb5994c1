find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_executable(gwdebug
  main.cpp
  cmd_generate.cpp
  cmd_bench.cpp
  cmd_info.cpp
  headless_context.cpp
  inference_options.cpp
  snapshot.cpp
  view_options.cpp
  window.cpp
)
target_compile_definitions(gwdebug PRIVATE GW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(gwdebug PRIVATE gwcore gwscenegen gwviewer CLI11::CLI11 glfw OpenGL::EGL)
