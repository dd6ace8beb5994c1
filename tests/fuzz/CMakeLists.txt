# Fuzzing (issue 14): a libFuzzer target per reader of user files, built in a tree of its own with
# clang (tools/test-all.sh: build-fuzz, -DGW_FUZZ=ON), and a seeded mutation loop for the Python
# ScenarioNet importer. Per target, two tests:
#   fuzz_NAME_corpus  replays tests/fuzz/corpus/NAME once: the seeds and every crash input ever
#                     found, kept there as regression cases;
#   fuzz_NAME         fuzzes for GW_FUZZ_SECONDS, new inputs into the build tree (never the
#                     source tree), with dict/NAME.dict (the format's keywords) for mutations; a
#                     crash is written to crashes/NAME-* and fails the test.
set(GW_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs in the test suite")
# A fixed seed: the test run is a regression and smoke check that must not turn red by chance
# (a clock seed once found a new input mid-CI); exploring is for longer runs (docs/fuzzing.md).
set(GW_FUZZ_SEED 1 CACHE STRING "Seed of the test run's fuzzing")
set(GW_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with numpy")
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(work ${CMAKE_CURRENT_BINARY_DIR})
file(MAKE_DIRECTORY ${work}/crashes ${work}/cwd)

foreach(name scene_json safetensors weights commonroad bookmarks per_frame_csv snapshot_suite
             planner_reply)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE gwcore)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  file(MAKE_DIRECTORY ${work}/generated/${name})
  # WORKING_DIRECTORY: a scene's "tensors" names a file beside the scene; here that is an empty
  # folder.
  add_test(NAME fuzz_${name}_corpus COMMAND fuzz_${name} -runs=0 ${corpus}/${name}
           WORKING_DIRECTORY ${work}/cwd)
  add_test(NAME fuzz_${name}
           COMMAND fuzz_${name} -max_total_time=${GW_FUZZ_SECONDS} -seed=${GW_FUZZ_SEED} -timeout=10
                   -rss_limit_mb=2048
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict
                   -print_final_stats=1 -artifact_prefix=${work}/crashes/${name}-
                   ${work}/generated/${name} ${corpus}/${name}
           WORKING_DIRECTORY ${work}/cwd)
  set_tests_properties(fuzz_${name} PROPERTIES DEPENDS fuzz_${name}_corpus)
endforeach()

# The ScenarioNet seed is a pickle, so it is written at test time from code (write_seeds.py)
# rather than committed: no recorded-data format sits in the repository.
add_test(NAME fuzz_scenarionet_seed
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/write_seeds.py ${work}/seeds --only scenarionet)
set_tests_properties(fuzz_scenarionet_seed PROPERTIES FIXTURES_SETUP scenarionet_seed)
add_test(NAME fuzz_scenarionet
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_scenarionet.py
                 --seconds ${GW_FUZZ_SECONDS} --seed ${GW_FUZZ_SEED} --corpus ${work}/seeds/scenarionet
                 --crashes ${work}/crashes)
set_tests_properties(fuzz_scenarionet PROPERTIES FIXTURES_REQUIRED scenarionet_seed)
# The project's packages from the source tree (python/pyproject.toml), as the other tests have them.
set_tests_properties(fuzz_scenarionet_seed fuzz_scenarionet PROPERTIES
                     ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/python)
