# gwdebug eval: tables, sweeps and its errors.
gw_cli_test(eval_model_and_baseline 0 "GraphWorld \\| 40 \\|" eval --quiet --model ${SMALL_WEIGHTS}
            ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_sweep 0 "tau=10 K=8 \\| 40 \\|" eval --quiet --model ${SMALL_WEIGHTS}
            --grid "tau=5,10 K=4,8" --horizons 1,2 ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_sweep_static 0 "static=ignore \\| 40 \\|" eval --quiet --model ${SMALL_WEIGHTS}
            --grid "static=keep,ignore" ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_partner_roles 0 "GraphWorld: 40 colliding frames. the partner was a neighbour in 14, trimmed by K in 26"
            eval --quiet --model ${SMALL_WEIGHTS} --k 1 ${BUILTIN}/urban_stop_and_go.gwscene.json)
gw_cli_test(eval_ground_truth_overlaps 0 "ground-truth ego itself overlaps an agent's box at 0 of 480 future steps .in 0 of 40 frames"
            eval --quiet --no-baseline --model ${SMALL_WEIGHTS} ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_bad_static 2 "grid: static: expected keep or ignore, found 'drop'" eval
            --model ${SMALL_WEIGHTS} --grid "static=drop" ${BUILTIN}/highway_merge.gwscene.json)
# A user's planner's recorded plans, scored as their own row (issue 16).
set(GW_RECORDED_DIR ${CMAKE_CURRENT_BINARY_DIR}/recorded)
add_test(NAME python_writes_recorded_scene
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_recorded_scene.py ${GW_RECORDED_DIR})
set_tests_properties(python_writes_recorded_scene PROPERTIES FIXTURES_SETUP recorded_scene)
gw_cli_test(eval_recorded 0 "recorded \\| 8 \\| 0.50 \\| 0.50 \\| 0.50 \\| 0.00" eval --quiet
            --recorded --horizons 1,2,3 ${GW_RECORDED_DIR})
set_tests_properties(cli_eval_recorded PROPERTIES FIXTURES_REQUIRED recorded_scene)
gw_cli_test(eval_recorded_without_recordings 2
            "--recorded: none of these scenes has recorded.plan tensors" eval --recorded
            ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_bad_grid 2 "--grid: grid: K: 'x' is not an integer" eval --model ${SMALL_WEIGHTS}
            --grid "K=4,x" ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_missing_scene 2 "nowhere.gwscene.json: no such file or folder" eval nowhere.gwscene.json)
gw_cli_test(eval_folder_without_scenes 2 "no NAME.gwscene.json files in this folder" eval
            ${CMAKE_CURRENT_SOURCE_DIR}/eval)
gw_cli_test(eval_bad_compare 2 "--compare: expected NAME=WEIGHTS" eval --model ${SMALL_WEIGHTS}
            --compare nameless ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_scene_as_weights 1 "highway_merge.gwscene.json: header" eval --model
            ${BUILTIN}/highway_merge.gwscene.json ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_bad_horizon 2 "--horizons" eval --quiet --model ${SMALL_WEIGHTS} --horizons 7
            ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_truncated_scene 1 "truncated.gwscene.json" eval --model ${SMALL_WEIGHTS}
            ${BAD}/truncated.gwscene.json)

# eval --per-frame: one line per scene, frame and row, and the table is their mean.
add_test(NAME eval_per_frame_matches_the_table
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval/check_per_frame.py
                 $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/per_frame
                 ${BUILTIN}/urban_stop_and_go.gwscene.json ${BUILTIN}/highway_cut_in.gwscene.json
                 -- --model ${SMALL_WEIGHTS} --grid "tau=6,12 K=1,3")
# The process orchestration around the same eval code (the shard counts, merges, GNU parallel,
# Slurm) runs in the Release build only: in the sanitizer build gwcore_tests' RunStore and merge
# cases and the error script below cover these code paths.
if(GW_SANITIZE)
  set(GW_SHARD_COUNTS "")
  set(GW_MERGE_COUNTS "")
else()
  set(GW_SHARD_COUNTS 2 3 7)
  set(GW_MERGE_COUNTS 1 3)
endif()
# eval --shard I/N: any N splits the units so that together they are the whole run, each once.
foreach(n ${GW_SHARD_COUNTS})
  add_test(NAME eval_shards_${n}_cover_the_run_once
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval/check_shards.py
                   $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/shards_${n} ${n}
                   ${BUILTIN}/urban_stop_and_go.gwscene.json ${BUILTIN}/highway_cut_in.gwscene.json
                   ${BUILTIN}/pedestrian_crossing.gwscene.json
                   -- --model ${SMALL_WEIGHTS} --grid "tau=6,12 K=1,3")
endforeach()
gw_cli_test(eval_bad_shard 2 "--shard: expected I/N with 1 <= I <= N, found '4/3'" eval --quiet
            --model ${SMALL_WEIGHTS} --shard 4/3 ${BUILTIN}/highway_cut_in.gwscene.json)
gw_cli_test(eval_shard_without_work 2 "--shard: 9/9 has no work" eval --quiet --no-baseline
            --model ${SMALL_WEIGHTS} --shard 9/9 ${BUILTIN}/highway_cut_in.gwscene.json)
# eval merge: the shards' --resume folders give the single run's tables, byte for byte.
foreach(n ${GW_MERGE_COUNTS})
  add_test(NAME eval_merge_of_${n}_shards_equals_one_run
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval/check_merge.py
                   $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/merge_${n} ${n} ${BUILTIN}
                   -- --model ${SMALL_WEIGHTS} --grid "tau=6,12 K=1,3")
endforeach()
if(NOT GW_SANITIZE)
  add_test(NAME eval_merge_with_baselines_equals_one_run
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval/check_merge.py
                   $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/merge_baselines 2 ${BUILTIN}
                   -- --model ${SMALL_WEIGHTS})
endif()
# The error paths of merge and resume, and resume after SIGKILL: orchestration around code that
# gwcore_tests' RunStore cases run under the sanitizers; the Release tree runs these.
if(NOT GW_SANITIZE)
  add_test(NAME eval_merge_and_resume_errors
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval/check_merge_errors.py
                   $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/merge_errors ${SMALL_WEIGHTS}
                   ${PROJECT_SOURCE_DIR}/assets/models/graphworld-demo.safetensors ${BUILTIN}/highway_cut_in.gwscene.json
                   ${BUILTIN}/highway_merge.gwscene.json)
  # eval --resume: SIGKILL halfway through a slow planner's row, then finish the rest.
  add_test(NAME eval_resume_after_sigkill
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval/check_resume.py
                   $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/resume
                   "${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/planner/fake_planner.py --delay-ms 3"
                   ${BUILTIN} -- --model ${SMALL_WEIGHTS})
endif()
if(NOT GW_SANITIZE)
  # A real single-node Slurm (slurmctld, slurmd and munged started by the test): a 4-task array
  # of tools/slurm/eval-array.sh and its merge equal a single run. Skipped (77) without root or
  # without the packages.
  add_test(NAME slurm_array_merge_equals_one_run
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/slurm/check_slurm_array.py
                   $<TARGET_FILE:gwdebug> ${PROJECT_SOURCE_DIR}/tools/slurm/eval-array.sh
                   ${CMAKE_CURRENT_BINARY_DIR}/slurm ${BUILTIN}
                   -- --model ${SMALL_WEIGHTS} --grid "tau=6,12")
  set_tests_properties(slurm_array_merge_equals_one_run PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400
                       RUN_SERIAL TRUE LABELS slurm
                       ENVIRONMENT_MODIFICATION
                       PYTHONPATH=path_list_append:${CMAKE_CURRENT_SOURCE_DIR}/eval)
  # docs/cli.md's GNU parallel example: 4 shards at once, merged, equal to one run.
  add_test(NAME eval_gnu_parallel_shards_merge
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/eval/check_gnu_parallel.sh $<TARGET_FILE:gwdebug>
                   ${CMAKE_CURRENT_BINARY_DIR}/gnu_parallel ${BUILTIN} ${SMALL_WEIGHTS})
  set_tests_properties(eval_gnu_parallel_shards_merge PROPERTIES SKIP_RETURN_CODE 77)
endif()
# tools/slurm/eval-array.sh's refusals, each one line (no Slurm needed).
add_test(NAME slurm_eval_array_errors
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/check_eval_array_errors.sh
                 ${PROJECT_SOURCE_DIR}/tools/slurm/eval-array.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/eval_array_errors)
