add_executable(gwdebug
  main.cpp
  cmd_generate.cpp
  cmd_info.cpp
)
target_link_libraries(gwdebug PRIVATE gwcore gwscenegen CLI11::CLI11)
