# The real window under Xvfb (Release build only: the sanitizer build's GL smoke tests are in
# golden.cmake).
if(GW_SANITIZE)
  return()
endif()
# The window draws what the snapshot draws.
add_test(NAME window_matches_snapshot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_window_matches_snapshot.sh
                 $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/window
                 ${BUILTIN}/pedestrian_crossing.gwscene.json --model ${SMALL_WEIGHTS} --frame 14
                 --select 37 --radius 9)
# A new user's first minute in the real window, driven by xdotool: keys, a table row, Ctrl+click
# typing into a slider, F12, Ctrl+Q; the result must match the snapshot of the same state.
add_test(NAME window_click_through
         COMMAND timeout 300 xvfb-run -a -s "-screen 0 1600x900x24"
                 ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/window/click_through.py
                 $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS} ${BUILTIN}/urban_stop_and_go.gwscene.json
                 ${CMAKE_CURRENT_BINARY_DIR}/click_through)
# The user's planner in the real window: type K = 1, see the external planner's new plan.
add_test(NAME window_planner_changes_k
         COMMAND timeout 300 xvfb-run -a -s "-screen 0 1600x900x24"
                 ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/window/planner_k.py
                 $<TARGET_FILE:gwdebug> ${GW_PYTHON} ${SMALL_WEIGHTS}
                 ${BUILTIN}/urban_stop_and_go.gwscene.json ${CMAKE_CURRENT_BINARY_DIR}/planner_k)
# Why the plan collides, in the real window: click the collision row (the partner is inspected),
# exclude it, Ctrl+Z.
add_test(NAME window_collision_row_exclude_undo
         COMMAND timeout 300 xvfb-run -a -s "-screen 0 1600x900x24"
                 ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/window/collision_undo.py
                 $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS} ${BUILTIN}/urban_stop_and_go.gwscene.json
                 ${CMAKE_CURRENT_BINARY_DIR}/collision_undo)
# Drag the border between the scene view and the right-hand panels; it is kept on restart.
add_test(NAME window_splitter_drag
         COMMAND timeout 300 xvfb-run -a -s "-screen 0 1600x900x24"
                 ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/window/splitter_drag.py
                 $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS} ${BUILTIN}/urban_stop_and_go.gwscene.json
                 ${CMAKE_CURRENT_BINARY_DIR}/splitter_drag)
# Click the first row of an evaluation's per-frame results in the failure finder: its scene opens
# at its frame with the row's settings.
add_test(NAME window_results_jump
         COMMAND timeout 300 xvfb-run -a -s "-screen 0 1600x900x24"
                 ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/window/results_jump.py
                 $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS} ${BUILTIN} ${GW_RESULTS_CSV}
                 ${CMAKE_CURRENT_BINARY_DIR}/results_jump)
set_tests_properties(window_results_jump PROPERTIES FIXTURES_REQUIRED builtin_per_frame)
# Click a cell of the Sweep panel's tau x K heatmap: its settings apply.
add_test(NAME window_sweep_click
         COMMAND timeout 300 xvfb-run -a -s "-screen 0 1600x900x24"
                 ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/window/sweep_click.py
                 $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS} ${BUILTIN}/urban_stop_and_go.gwscene.json
                 ${CMAKE_CURRENT_BINARY_DIR}/sweep_click)
# Each drives a real window against the clock: alone, so that a busy machine does not starve it.
set_tests_properties(window_matches_snapshot window_click_through window_planner_changes_k
                     window_collision_row_exclude_undo window_splitter_drag window_results_jump window_sweep_click
                     PROPERTIES RUN_SERIAL TRUE)
