add_executable(gwdebug
  main.cpp
  cmd_generate.cpp
  cmd_bench.cpp
  cmd_info.cpp
  inference_options.cpp
)
target_link_libraries(gwdebug PRIVATE gwcore gwscenegen CLI11::CLI11)
