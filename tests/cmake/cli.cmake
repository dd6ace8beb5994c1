# gwdebug info, generate and the top-level options; the sources' formatting.
gw_cli_test(info_builtin 0 "frames +40 at 0.500 s" info ${BUILTIN}/highway_cut_in.gwscene.json)
gw_cli_test(info_road_map 0 "road +[0-9]+ drivable areas: road [0-9]+ intersection [0-9]+. [0-9]+ lanes \\([0-9]+ in intersections, [0-9]+ with a speed limit\\). route [0-9]+ lanes" info ${BUILTIN}/unprotected_left_turn.gwscene.json)
gw_cli_test(info_traffic_lights 0 "signals +4 traffic lights. states over the frames: red [0-9]+ yellow [0-9]+ green" info ${BUILTIN}/urban_stop_and_go.gwscene.json)
gw_cli_test(info_weights 0 "model +C 16, heads 2, M 3" info ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/head_small/weights.safetensors)
add_test(NAME cli_open_without_display
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 1 "cannot open a window .*DISPLAY"
                 $<TARGET_FILE:gwdebug> ${BUILTIN}/unprotected_left_turn.gwscene.json)
gw_cli_test(info_all_builtin 0 "overtake_slow_vehicle" info ${BUILTIN}/highway_cut_in.gwscene.json
            ${BUILTIN}/unprotected_left_turn.gwscene.json ${BUILTIN}/pedestrian_crossing.gwscene.json
            ${BUILTIN}/highway_merge.gwscene.json ${BUILTIN}/urban_stop_and_go.gwscene.json
            ${BUILTIN}/overtake_slow_vehicle.gwscene.json)
gw_cli_test(info_missing_file 2 "files: File does not exist" info /nonexistent.gwscene.json)
gw_cli_test(unknown_option 2 "--frobnicate" info --frobnicate ${BUILTIN}/highway_cut_in.gwscene.json)
gw_cli_test(unknown_subcommand_file 1 "cannot open" no-such-scene.gwscene.json)
gw_cli_test(info_truncated 1 "^error: .*truncated.gwscene.json: not valid JSON" info ${BAD}/truncated.gwscene.json)
gw_cli_test(info_bad_version 1 "^error: .*bad_version.gwscene.json: version: unsupported version 7" info ${BAD}/bad_version.gwscene.json)
gw_cli_test(info_duplicate_id 1 "frames\\[1\\].agents\\[1\\].id: duplicate track id 4" info ${BAD}/duplicate_id.gwscene.json)
gw_cli_test(info_bad_tensor 1 "tensor 'frames.0.instance_features': expected shape \\[N, C\\] with N = 1" info ${BAD}/bad_tensor.gwscene.json)
gw_cli_test(generate_bad_only 2 "no built-in scene named 'nope'" generate builtin -o ${CMAKE_CURRENT_BINARY_DIR}/gen --only nope)
gw_cli_test(generate_negative_seed 2 "^error: --seed: a seed is 0 to 18446744073709551615, not -1$" generate corpus --count 2 --seed -1 -o ${CMAKE_CURRENT_BINARY_DIR}/gen_neg)
gw_cli_test(generate_seed_wraps 2 "^error: --seed: 18446744073709551615 [+] --count 2 - 1 passes the largest seed, 18446744073709551615$" generate corpus --count 2 --seed 18446744073709551615 -o ${CMAKE_CURRENT_BINARY_DIR}/gen_wrap)
gw_cli_test(generate_corpus 0 "generated 4/4" generate corpus --count 4 --seed 1000 -o ${CMAKE_CURRENT_BINARY_DIR}/corpus)

# Sources follow the repository's .clang-format (checked once: the formatting is the same in
# both builds).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT AND NOT GW_SANITIZE)
  file(GLOB_RECURSE GW_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/app/*.[ch]pp ${PROJECT_SOURCE_DIR}/core/*.[ch]pp
       ${PROJECT_SOURCE_DIR}/viewer/*.[ch]pp ${PROJECT_SOURCE_DIR}/scenes/*.[ch]pp
       ${PROJECT_SOURCE_DIR}/tests/*.[ch]pp)
  add_test(NAME clang_format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${GW_SOURCES})
endif()
# The docs' lists of code facts (settings, panels, CSV columns) equal what the code defines
# (tools/generated_docs.py; tools/update-docs.sh rewrites them).
if(GW_PYTHON_ONLY_TESTS)
  add_test(NAME docs_lists_match_the_code
           COMMAND ${GW_PYTHON} ${PROJECT_SOURCE_DIR}/tools/generated_docs.py $<TARGET_FILE:gwdebug>
                   --check)
endif()
# The Python side follows the repository's .flake8 (Debian's python3-flake8).
if(GW_PYTHON_ONLY_TESTS)
  add_test(NAME python_flake8 COMMAND ${GW_PYTHON} -m flake8 ${PROJECT_SOURCE_DIR}/python
                                      ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tools
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
# gwdebug info: a weight file's training history (issue 17's model card, first part).
add_test(NAME cli_info_training_history
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_info_history.py
                 $<TARGET_FILE:gwdebug> ${PROJECT_SOURCE_DIR}/assets/models/graphworld-demo.safetensors
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/head_small/weights.safetensors
                 ${CMAKE_CURRENT_BINARY_DIR}/info_history)

# Closed loop (docs/closed-loop.md). Release only: the simulation's C++ runs under the sanitizers
# in gwscore_tests; these whole runs would take minutes there.
if(NOT GW_SANITIZE)
  add_test(NAME cli_simulate_writes_a_deterministic_run
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/simulate_run.sh $<TARGET_FILE:gwdebug>
                   ${CMAKE_CURRENT_BINARY_DIR}/simulate_run ${BUILTIN}/highway_merge.gwscene.json)
  gw_cli_test(simulate_human_follows_the_log 0 "divergence mean 0\\.[0-4][0-9] m"
              simulate ${BUILTIN}/urban_stop_and_go.gwscene.json --baseline human --replan-every 1)
  gw_cli_test(simulate_pdm_closed 0 "planner +PDM-Closed: 196 steps .* 39 replans"
              simulate ${BUILTIN}/highway_cut_in.gwscene.json --baseline pdm-closed --quiet)
  gw_cli_test(simulate_unknown_baseline 2 "--baseline: expected cv, pdm-closed or human, found 'idm'"
              simulate ${BUILTIN}/highway_cut_in.gwscene.json --baseline idm)
  gw_cli_test(simulate_start_past_the_end 2 "highway_cut_in.gwscene.json: start frame 999 leaves nothing to simulate"
              simulate ${BUILTIN}/highway_cut_in.gwscene.json --start 999)
  gw_cli_test(simulate_replan_out_of_range 2 "--replan-every: Value 31 not in range"
              simulate ${BUILTIN}/highway_cut_in.gwscene.json --replan-every 31)
  gw_cli_test(eval_closed_loop_reactive 0 "\\| PDM-Closed \\| 6 \\| 0\\.9[0-9]+ \\|"
              eval ${BUILTIN} --closed-loop reactive --baseline pdm-closed --no-baseline --quiet --model ${SMALL_WEIGHTS})
  gw_cli_test(eval_closed_loop_unknown_mode 2 "--closed-loop: expected nonreactive or reactive, found 'open'"
              eval ${BUILTIN}/highway_merge.gwscene.json --closed-loop open)
  gw_cli_test(eval_closed_loop_refuses_score 2 "--score: not with --closed-loop"
              eval ${BUILTIN}/highway_merge.gwscene.json --closed-loop nonreactive --score navsim)
  add_test(NAME eval_closed_loop_shards_resume_merge
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval/check_closed_loop_shards.py
                   $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/closed_loop_shards 3
                   ${BUILTIN}/urban_stop_and_go.gwscene.json ${BUILTIN}/highway_merge.gwscene.json
                   -- --closed-loop reactive --baseline pdm-closed --model ${SMALL_WEIGHTS})
endif()
