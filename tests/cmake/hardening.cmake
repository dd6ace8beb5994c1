# Hostile and careless input: valid but absurd scenes must render quickly, invalid ones give one
# line naming the file and field (issue 14). The inputs are written at test time.
set(GW_HOSTILE_DIR ${CMAKE_CURRENT_BINARY_DIR}/hostile)
add_test(NAME python_writes_hostile_scenes
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_hostile_scenes.py ${GW_HOSTILE_DIR}
                 $<$<BOOL:${GW_SANITIZE}>:--small>)
set_tests_properties(python_writes_hostile_scenes PROPERTIES FIXTURES_SETUP hostile_scenes)

# A 20,000 km divider used to take minutes and gigabytes (the dashed line was walked in full);
# now only what the camera sees is. expect.sh's 60 s timeout makes a hang a failure.
gw_snapshot_cli_test(snapshot_huge_divider SMOKE 0 "wrote .*huge_divider.png"
                     ${GW_HOSTILE_DIR}/huge_divider.gwscene.json --no-model
                     --snapshot ${GW_HOSTILE_DIR}/huge_divider.png)
gw_cli_test(info_map_point_past_the_bound 1
            "far_map.gwscene.json: map\\[0\\].points\\[1\\].y: expected a coordinate \\(m\\) within"
            info ${GW_HOSTILE_DIR}/far_map.gwscene.json)
set_tests_properties(cli_snapshot_huge_divider cli_info_map_point_past_the_bound PROPERTIES
                     FIXTURES_REQUIRED hostile_scenes)
# Seconds, not minutes: the old walk of these two lines took far longer (measured: 9.5 s and
# 1.1 GB for 10,000 km of divider alone).
set_property(TEST cli_snapshot_huge_divider APPEND PROPERTY ENVIRONMENT GW_EXPECT_TIMEOUT=15)

# Names from files reach the terminal with their control characters escaped.
add_test(NAME cli_terminal_escapes_are_escaped
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_terminal_escapes.py
                 $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/terminal_escapes)
set_tests_properties(cli_terminal_escapes_are_escaped PROPERTIES
                     ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/python)
# 500,000 map points used to cost about 0.4 GB of map geometry in a snapshot; what a frame builds
# is now bounded by what the view shows.
if(NOT GW_SANITIZE)
  add_test(NAME snapshot_memory_is_bounded_by_the_view
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_map_memory.py
                   $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/map_memory)
  set_tests_properties(snapshot_memory_is_bounded_by_the_view PROPERTIES
                       ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/python)
endif()
# A crowd of 10,000 agents used to take 9-19 s and 0.9 GB (a mesh for every car, quadratic
# lookups by id); the nearest 300 now get meshes and the rest flat boxes.
gw_snapshot_cli_test(snapshot_crowd 0 "wrote .*crowd.png"
                     ${GW_HOSTILE_DIR}/crowd.gwscene.json --snapshot ${GW_HOSTILE_DIR}/crowd.png)
# 2,000 frames at K=256 fully connected: the per-frame series stops at its budget and says so.
gw_snapshot_cli_test(snapshot_series_budget 0
                     "note: the per-frame series stopped at its 1 s budget after [0-9]+ of 2000 frames"
                     ${GW_HOSTILE_DIR}/long.gwscene.json --strategy nearest --graph full --k 256
                     --series-budget 1 --snapshot ${GW_HOSTILE_DIR}/long.png)
if(NOT GW_SANITIZE)  # not SMOKE tests: the Release build's only
  set_tests_properties(cli_snapshot_crowd cli_snapshot_series_budget PROPERTIES
                       FIXTURES_REQUIRED hostile_scenes)
  set_property(TEST cli_snapshot_crowd cli_snapshot_series_budget APPEND PROPERTY ENVIRONMENT
               GW_EXPECT_TIMEOUT=30)
endif()

# Non-regular files are refused before they are opened: a FIFO would block the open for ever.
add_test(NAME cli_fifo_inputs_are_refused
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/fifo_inputs.sh $<TARGET_FILE:gwdebug>
                 ${CMAKE_CURRENT_BINARY_DIR}/fifo ${BUILTIN}/highway_merge.gwscene.json ${SMALL_WEIGHTS})

# A scene file named like an option: the parse error says what to do.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/dash/-x.gwscene.json "{}")
add_test(NAME cli_file_named_like_an_option
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 2 "-x.gwscene.json is a file: write ./-x.gwscene.json"
                 $<TARGET_FILE:gwdebug> info -x.gwscene.json
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/dash)

# Weights that overflow: eval and the snapshot stop with the frame and the settings, instead of
# reporting "n/a" metrics with exit 0.
set(GW_OVERFLOW_WEIGHTS ${GW_HOSTILE_DIR}/overflowing.safetensors)
add_test(NAME python_writes_overflowing_weights
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_overflowing_weights.py
                 ${SMALL_WEIGHTS} ${GW_OVERFLOW_WEIGHTS})
set_tests_properties(python_writes_overflowing_weights PROPERTIES FIXTURES_SETUP overflowing_weights)
gw_cli_test(eval_non_finite_plan 1
            "highway_merge.gwscene.json: frame [0-9]+: the model's output is not finite \\(plan_traj\\[.*with strategy=radius tau=12 K=3"
            eval --quiet --model ${GW_OVERFLOW_WEIGHTS} ${BUILTIN}/highway_merge.gwscene.json)
gw_snapshot_cli_test(snapshot_non_finite_plan SMOKE 1
                     "highway_merge.gwscene.json: frame 20: the model's output is not finite"
                     ${BUILTIN}/highway_merge.gwscene.json --model ${GW_OVERFLOW_WEIGHTS}
                     --snapshot ${GW_HOSTILE_DIR}/never.png)
set_tests_properties(cli_eval_non_finite_plan cli_snapshot_non_finite_plan PROPERTIES
                     FIXTURES_REQUIRED overflowing_weights)

# Running out of memory while reading an input names the input.
if(NOT GW_SANITIZE)
  add_test(NAME cli_out_of_memory_names_the_file
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/out_of_memory.sh $<TARGET_FILE:gwdebug>
                   ${CMAKE_CURRENT_BINARY_DIR}/oom ${BUILTIN}/highway_merge.gwscene.json)
endif()
