# Every test, one file per feature in tests/cmake/ (as F3D's tests.<feature>.cmake). This file
# holds the helpers they share.
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that size their work for the build: the sanitizer build checks memory, not statistics.
if(GW_SANITIZE)
  add_compile_definitions(GW_SANITIZED_BUILD=1)
endif()

# The code under test is built as shipped (core at -O3); the test code itself gains nothing from
# -O3 but compile time, about a third of the Release build's.
add_compile_options($<$<CONFIG:Release>:-O1>)
# The sanitizer tree keeps line tables (-g1) for the code under test, whose reports need them; the
# test code's own frames show by function name, and building it without them saves a quarter of
# its compile time.
if(GW_SANITIZE)
  add_compile_options(-g0)
endif()

set(BUILTIN ${PROJECT_SOURCE_DIR}/scenes/builtin)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad)
set(SMALL_WEIGHTS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/head_small/weights.safetensors)
set(GW_PYTHON_ENV ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python)
# Every test's Python (and every planner a test starts) imports the project's packages from the
# source tree, as `pip install -e python` would give them (python/pyproject.toml).
set(GW_TEST_PYTHONPATH PYTHONPATH=${PROJECT_SOURCE_DIR}/python)

# Tests of Python code alone (the reference's unit tests, training) run in one build only: the
# sanitizers have nothing to check there.
if(GW_SANITIZE)
  set(GW_PYTHON_ONLY_TESTS OFF)
else()
  set(GW_PYTHON_ONLY_TESTS ON)
endif()

# The recorded samples for the import tests live beside the checkout (../shared/data); a clone
# elsewhere finds them at the machine's shared folder. Set GW_SHARED_DATA to point anywhere else.
set(GW_SHARED_DATA "" CACHE PATH "Recorded samples for import tests (default: search)")
if(NOT GW_SHARED_DATA)
  foreach(candidate ${PROJECT_SOURCE_DIR}/../shared/data /work/shared/data)
    if(EXISTS ${candidate}/commonroad AND NOT GW_SHARED_DATA)
      get_filename_component(GW_SHARED_DATA ${candidate} ABSOLUTE)
    endif()
  endforeach()
endif()

# Where the tests find the source tree and the samples (support/source_dir.hpp).
add_library(gw_test_paths STATIC support/source_dir.cpp)
target_include_directories(gw_test_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gw_test_paths PRIVATE GW_SOURCE_DIR_PATH="${PROJECT_SOURCE_DIR}"
                           GW_SHARED_DATA_PATH="${GW_SHARED_DATA}")

# A GoogleTest executable whose tests ctest lists one by one (GTEST_SKIP shows as skipped);
# GW_SOURCE_DIR names the source tree. gw_add_gtest(NAME SOURCES... [ENVIRONMENT VAR=VALUE]).
function(gw_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "ENVIRONMENT")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE gwscenegen gw_test_paths GTest::gtest_main)
  gw_precompile_test_headers(${name})
  # One translation unit per suite: GoogleTest's and nlohmann's templates are then instantiated
  # once instead of once per file.
  gw_unity(${name} 0)
  # Test files keep their fixtures in anonymous namespaces; included into a unity file they are no
  # longer the main file, and GCC would warn about every TEST_F/TEST_P base.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  # One variable at most: gtest_discover_tests flattens a list of them. The C++ tests that start
  # Python give PYTHONPATH on the command they run (tests/planner/planner_commands.hpp).
  if(arg_ENVIRONMENT)
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
  else()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
  endif()
endfunction()

# GoogleTest headers are the heaviest part of every test file: parse them once per build.
function(gw_precompile_test_headers name)
  if(NOT TARGET gw_test_pch)
    add_library(gw_test_pch STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/pch_anchor.cpp)
    target_link_libraries(gw_test_pch PRIVATE gwcore GTest::gtest)
    target_precompile_headers(gw_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <nlohmann/json.hpp>)
  endif()
  target_precompile_headers(${name} REUSE_FROM gw_test_pch)
endfunction()

# A test binary added as one ctest entry: GTEST_SKIP shows as skipped, not passed.
function(gw_add_gtest_binary_test name)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

# Tests that render through Mesa (EGL or GLX). Mesa's driver keeps two small blocks to the end and
# is unloaded before LeakSanitizer reports, so its stack has no module to suppress by name; in the
# sanitizer build these tests keep address and UB checks but not leak checks (our GL-free code is
# leak-checked by the other suites).
function(gw_gl_test name)
  if(GW_SANITIZE)
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endfunction()

# Command-line behaviour: exit codes and one-line errors naming the file and field.
function(gw_cli_test name code regex)
  add_test(NAME cli_${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh ${code} ${regex} $<TARGET_FILE:gwdebug> ${ARGN})
endfunction()

# A test that reads the recorded samples (GW_SHARED_DATA): registered whether or not they are
# there, and shown by ctest as skipped, with the reason, when they are not.
#   gw_shared_data_test(NAME COMMAND [ARGS...]); gw_shared_data_cli_test as gw_cli_test
function(gw_shared_data_test name)
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/needs_shared_data.sh "${GW_SHARED_DATA}"
                   ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()
function(gw_shared_data_cli_test name code regex)
  gw_shared_data_test(cli_${name} ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh ${code} ${regex}
                      $<TARGET_FILE:gwdebug> ${ARGN})
endfunction()

# A reference fixture written by the PyTorch side once per version of python/ (cached_fixture.sh)
# and linked at DIR; ARGS go to graphworld.make_fixture.
function(gw_reference_fixture name dir)
  add_test(NAME reference_writes_${name}_fixture
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/model/cached_fixture.sh ${dir}
                   ${PROJECT_SOURCE_DIR}/python -- ${GW_PYTHON_ENV} ${GW_PYTHON}
                   -m graphworld.make_fixture ${ARGN})
  set_tests_properties(reference_writes_${name}_fixture PROPERTIES FIXTURES_SETUP head_${name})
endfunction()

foreach(feature unit interop cli model bench eval import score training planner golden window
        hardening package)
  include(cmake/${feature}.cmake)
endforeach()

# The tests added with add_test get that PYTHONPATH (the GoogleTest ones give it themselves).
get_property(gw_tests DIRECTORY PROPERTY TESTS)
foreach(test ${gw_tests})
  set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT ${GW_TEST_PYTHONPATH})
endforeach()
