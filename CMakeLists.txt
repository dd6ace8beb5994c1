cmake_minimum_required(VERSION 3.25)
project(gwdebug VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "GraphWorld scenario debugger: see why a driving planner planned what it did")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GW_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(GW_BUILD_TESTS "Build the test suite" ON)
# Off: the binary runs on any x86-64 (the product kernel picks AVX-512, AVX2 or SSE2 at run time,
# core/src/nn/streamed_product.cpp). On: faster elsewhere for this machine only.
option(GW_NATIVE "Optimise for this machine's CPU (-march=native); the binary runs only on such CPUs"
       OFF)
option(GW_CCACHE "Compile through ccache when it is installed" ON)
option(GW_FUZZ "Build only the core library and its libFuzzer targets (clang; tests/fuzz)" OFF)
option(GW_UNITY "Unity builds (a few translation units per target): about half the compile time"
       ON)

# gw_unity(TARGET BATCH): BATCH source files per translation unit (0: all). Turn GW_UNITY off to
# check that every file includes what it uses.
function(gw_unity target batch)
  if(GW_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
  endif()
endfunction()

if(GW_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(GW_CCACHE_PROGRAM ccache)
  if(GW_CCACHE_PROGRAM)
    # The sloppiness lets ccache cache compilations that use a precompiled header; the base
    # folder and no hashed working folder let a fresh clone elsewhere (as CI's) hit the cache.
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${GW_CCACHE_PROGRAM})
  endif()
endif()

add_compile_options(-Wall -Wextra)
if(GW_NATIVE)
  add_compile_options(-march=native)
endif()
if(GW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GW_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Every library the targets link is instrumented for coverage and checked by ASan and UBSan;
  # the targets themselves add libFuzzer's main (-fsanitize=fuzzer at link time).
  foreach(config DEBUG RELEASE RELWITHDEBINFO MINSIZEREL)
    set(CMAKE_CXX_FLAGS_${config} "-O1 -g1")
  endforeach()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GW_SANITIZE)
  # Assertions on (no NDEBUG in any build type) at -O1: the sanitizers check logic, not speed.
  foreach(config DEBUG RELEASE RELWITHDEBINFO MINSIZEREL)
    set(CMAKE_CXX_FLAGS_${config} "-O1 -g1")  # -g1: line tables for the reports' stacks
  endforeach()
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# With clang the sanitizer build also builds and runs the libFuzzer targets (tests/fuzz): the core
# library is instrumented for coverage as well, and no second tree compiles it again.
if(GW_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND GW_BUILD_TESTS)
  set(GW_FUZZ_TARGETS ON)
else()
  set(GW_FUZZ_TARGETS OFF)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

set(GW_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with torch and numpy")

add_subdirectory(core)
if(GW_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(scenes)
add_subdirectory(viewer)
add_subdirectory(app)

if(GW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GW_FUZZ_TARGETS)
  add_subdirectory(tests/fuzz)
endif()

# cpack -G DEB: a Debian package of the installed tree (app/CMakeLists.txt), its dependencies the
# Debian runtime packages of the libraries gwdebug links (dpkg-shlibdeps) and the Python the
# importer needs.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gwdebug)
set(CPACK_PACKAGE_VENDOR "The gwdebug authors")
set(CPACK_PACKAGE_CONTACT "The gwdebug authors <gwdebug@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Mesa's EGL and GL drivers are loaded at run time (GLVND), so dpkg-shlibdeps cannot see them; the
# headless snapshot on a machine without a GPU needs their llvmpipe.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy, python3-shapely, libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-torch, xvfb")
set(CPACK_STRIP_FILES ON)
include(CPack)
