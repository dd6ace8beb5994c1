# The external planner: faults with scripted fake planners, and the PyTorch reference served as a
# planner against the C++ head.
gw_add_gtest(gwplanner_tests planner/test_external_planner.cpp planner/test_plan_queue.cpp
             planner/test_reference_planner.cpp
             ENVIRONMENT GW_PYTHON=${GW_PYTHON})
# Release only, as the doc examples below: the work is PyTorch's; the C++ side of an external
# planner's eval row is under the sanitizers in gwplanner_tests.
if(NOT GW_SANITIZE)
  add_test(NAME planner_reference_eval_row_equals_the_head
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/planner/eval_rows_match.py
                   $<TARGET_FILE:gwdebug> ${GW_PYTHON} ${BUILTIN})
endif()

# Faults through the CLI: one error line, exit 1, the planner named.
set(FAKE "${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/planner/fake_planner.py --mode")
gw_cli_test(eval_planner_crash 1 "exited with status 139 while planning. its stderr: fake planner: segmentation fault"
            eval ${BUILTIN}/highway_cut_in.gwscene.json --quiet --planner "${FAKE} crash")
gw_cli_test(eval_planner_hang 1 "no reply within 500 ms while planning"
            eval ${BUILTIN}/highway_cut_in.gwscene.json --quiet --planner "${FAKE} hang" --planner-timeout 0.5)
gw_cli_test(eval_planner_not_found 1 "exited with status 127 during the handshake"
            eval ${BUILTIN}/highway_cut_in.gwscene.json --quiet --planner "/nonexistent/planner")
gw_cli_test(bench_planner_overhead 0 "protocol overhead +[0-9.]+ ms"
            bench ${BUILTIN}/highway_cut_in.gwscene.json --planner "${FAKE} ok" --repeat 20)
# No planner process outlives gwdebug (clean exit, SIGTERM, SIGINT), and a crash is a crash even
# when a background child of the planner still holds its stdout. Release only: processes and
# signals, nothing the sanitizers look at.
if(NOT GW_SANITIZE)
  add_test(NAME planner_processes_end_with_gwdebug
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/planner/check_planner_processes.py
                   $<TARGET_FILE:gwdebug> ${BUILTIN}/highway_cut_in.gwscene.json
                   ${CMAKE_CURRENT_SOURCE_DIR}/planner/fake_planner.py)
endif()
# A plan beyond the scene's coordinate bound is a fault naming the element, not an L2 of 4e38.
gw_cli_test(eval_planner_huge_plan 1 "plan_traj: element \\[0, 2, 0\\] is 3e\\+38: beyond the scene coordinate bound"
            eval ${BUILTIN}/highway_cut_in.gwscene.json --quiet --planner "${FAKE} huge")
# A planner fault in a snapshot is the exit status, not only a line in the picture (and no picture).
gw_cli_test(snapshot_planner_crash 1 "frame [0-9]+: planner: .*exited with status 139 while planning"
            ${BUILTIN}/highway_cut_in.gwscene.json --planner "${FAKE} crash"
            --snapshot ${CMAKE_CURRENT_BINARY_DIR}/never_planner_crash.png)
gw_gl_test(cli_snapshot_planner_crash)
gw_cli_test(snapshot_expected_fault_missing 1 "--expect-planner-fault: the planner did not fault"
            ${BUILTIN}/highway_cut_in.gwscene.json --planner "${FAKE} ok" --expect-planner-fault
            --snapshot ${CMAKE_CURRENT_BINARY_DIR}/never_expected_fault.png)
gw_gl_test(cli_snapshot_expected_fault_missing)
# An empty --planner is a usage error in every command that takes one.
gw_cli_test(eval_empty_planner 2 "--planner: .*(missing|empty planner command)"
            eval ${BUILTIN}/highway_cut_in.gwscene.json --quiet --planner=)
gw_cli_test(snapshot_blank_planner 2 "--planner: empty planner command"
            ${BUILTIN}/highway_cut_in.gwscene.json --planner " " --snapshot ${CMAKE_CURRENT_BINARY_DIR}/never.png)
gw_cli_test(bench_needs_model_or_planner 2 "give either --model W or --planner CMD"
            bench ${BUILTIN}/highway_cut_in.gwscene.json)

# The recorded source's picture equals the replanned one (same weights, the committed small model;
# test_recorded_picture.cpp). The recording is also golden.cmake's.
if(NOT GW_SANITIZE)
  set(REC_DIR ${CMAKE_CURRENT_BINARY_DIR}/recorded_reference)
  set(REC_VIEW --frame 20 --panels scene,importance,kinematics --size 1200x700 --select 2)
  add_test(NAME planner_records_the_reference
           COMMAND ${GW_PYTHON_ENV} ${GW_PYTHON} -m graphworld.record
                   ${BUILTIN}/highway_cut_in.gwscene.json
                   --weights ${SMALL_WEIGHTS} --strategy nearest --k 8
                   -o ${REC_DIR}/highway_cut_in.gwscene.json)
  add_test(NAME planner_snapshot_recorded
           COMMAND gwdebug ${REC_DIR}/highway_cut_in.gwscene.json --no-model ${REC_VIEW}
                   --snapshot ${REC_DIR}/recorded.png)
  add_test(NAME planner_snapshot_replanned
           COMMAND gwdebug ${BUILTIN}/highway_cut_in.gwscene.json --model ${SMALL_WEIGHTS}
                   --strategy nearest --k 8 ${REC_VIEW} --snapshot ${REC_DIR}/replanned.png)
  set_tests_properties(planner_records_the_reference PROPERTIES FIXTURES_SETUP recorded_reference)
  set_tests_properties(planner_snapshot_recorded planner_snapshot_replanned PROPERTIES
                       FIXTURES_REQUIRED recorded_reference FIXTURES_SETUP recorded_pictures)
  add_executable(gwrecorded_picture_test planner/test_recorded_picture.cpp)
  target_link_libraries(gwrecorded_picture_test PRIVATE gwcore GTest::gtest_main)
  gw_add_gtest_binary_test(planner_recorded_picture_equals_replanned gwrecorded_picture_test)
  set_tests_properties(planner_recorded_picture_equals_replanned PROPERTIES
                       FIXTURES_REQUIRED recorded_pictures
                       ENVIRONMENT "GW_RECORDED_PNG=${REC_DIR}/recorded.png;GW_REPLANNED_PNG=${REC_DIR}/replanned.png")
  gw_gl_test(planner_snapshot_recorded)
  gw_gl_test(planner_snapshot_replanned)
endif()
if(NOT GW_SANITIZE)
  # The comparison can fail: the same recording against a replan with other settings.
  add_test(NAME planner_snapshot_replanned_k_1
           COMMAND gwdebug ${BUILTIN}/highway_cut_in.gwscene.json --model ${SMALL_WEIGHTS}
                   ${REC_VIEW} --strategy nearest --k 1
                   --snapshot ${REC_DIR}/replanned_k_1.png)
  set_tests_properties(planner_snapshot_replanned_k_1 PROPERTIES FIXTURES_SETUP recorded_pictures
                       FIXTURES_REQUIRED recorded_reference)
  gw_gl_test(planner_snapshot_replanned_k_1)
  gw_add_gtest_binary_test(planner_recorded_picture_differs_from_other_settings gwrecorded_picture_test)
  set_tests_properties(planner_recorded_picture_differs_from_other_settings PROPERTIES
                       FIXTURES_REQUIRED recorded_pictures WILL_FAIL TRUE
                       ENVIRONMENT "GW_RECORDED_PNG=${REC_DIR}/recorded.png;GW_REPLANNED_PNG=${REC_DIR}/replanned_k_1.png")
endif()

# docs/own-planner.md's examples, run as written (each under 30 lines).
if(NOT GW_SANITIZE)
  add_test(NAME planner_own_planner_doc_examples
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/planner/run_doc_examples.py
                   $<TARGET_FILE:gwdebug> ${GW_PYTHON})
endif()

# Asking for a plan source the session does not have is a usage error naming the option.
gw_cli_test(plan_source_recorded_without_recording 2
            "--plan-source: this scene has no recorded.plan tensors"
            ${BUILTIN}/highway_cut_in.gwscene.json --plan-source recorded --snapshot ${CMAKE_CURRENT_BINARY_DIR}/never.png)
gw_cli_test(plan_source_planner_without_planner 2 "--plan-source: needs --planner CMD"
            ${BUILTIN}/highway_cut_in.gwscene.json --plan-source planner --snapshot ${CMAKE_CURRENT_BINARY_DIR}/never.png)

if(NOT GW_SANITIZE)
  # Closed loop with an external planner: the SDK's log replay (it refuses a closed-loop request
  # before a reset, so this also checks the reset message) drives the log again; a planner of
  # before the reset message still drives; a crash mid-run is one line and exit 1.
  gw_cli_test(simulate_sdk_replay_planner 0 "divergence mean 0\\.[0-4][0-9] m"
              simulate ${BUILTIN}/urban_stop_and_go.gwscene.json --quiet --replan-every 1
              --planner "${GW_PYTHON} -m gwscene.replay_planner ${BUILTIN}/urban_stop_and_go.gwscene.json")
  gw_cli_test(simulate_planner_without_reset 0 "planner +fake-ok 1: 196 steps"
              simulate ${BUILTIN}/highway_cut_in.gwscene.json --quiet --planner "${FAKE} ok")
  gw_cli_test(simulate_planner_crash 1 "the planner failed after 1 steps: .*exited with status 139 while planning"
              simulate ${BUILTIN}/highway_cut_in.gwscene.json --quiet --planner "${FAKE} crash")
endif()
