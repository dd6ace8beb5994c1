cmake_minimum_required(VERSION 3.25)
project(gwdebug VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GW_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(GW_BUILD_TESTS "Build the test suite" ON)
option(GW_NATIVE "Optimise for this machine's CPU (-march=native)" ON)

add_compile_options(-Wall -Wextra)
if(GW_NATIVE)
  add_compile_options(-march=native)
endif()
if(GW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

set(GW_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with torch and numpy")

add_subdirectory(core)
add_subdirectory(scenes)
add_subdirectory(viewer)
add_subdirectory(app)

if(GW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
