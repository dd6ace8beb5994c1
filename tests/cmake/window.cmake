# The real window under Xvfb (Release build only: the sanitizer build's GL smoke tests are in
# golden.cmake).
if(GW_SANITIZE)
  return()
endif()
# gw_window_test(NAME SCRIPT ARGS...): tests/window/SCRIPT.py driving the real window under Xvfb
# at 1600x900 with xdotool; its output folder is appended. The scripts wait for the states the
# window reports (--state-file, tests/window/xdriver.py), never for time, so they run beside other
# tests on a loaded machine; the timeout only ends a hung window.
# Each test has its own X display number: xvfb-run -a picks a free one, but two picking at once
# can pick the same. -noreset: the server does not reset when the window, its last client, exits
# (xdotool would find no display for a moment).
set_property(GLOBAL PROPERTY GW_NEXT_DISPLAY 140)
function(gw_window_test name script)
  get_property(display GLOBAL PROPERTY GW_NEXT_DISPLAY)
  math(EXPR next "${display} + 1")
  set_property(GLOBAL PROPERTY GW_NEXT_DISPLAY ${next})
  add_test(NAME ${name}
           COMMAND timeout 900 xvfb-run -n ${display} -s "-screen 0 1600x900x24 -noreset"
                   ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/window/${script}.py ${ARGN}
                   ${CMAKE_CURRENT_BINARY_DIR}/${script})
  set_tests_properties(${name} PROPERTIES TIMEOUT 1000)
endfunction()

# The window draws what the snapshot draws.
add_test(NAME window_matches_snapshot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_window_matches_snapshot.sh
                 $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/window
                 ${BUILTIN}/pedestrian_crossing.gwscene.json --model ${SMALL_WEIGHTS} --frame 14
                 --select 37 --radius 9)
# A new user's first minute in the real window, driven by xdotool: keys, a table row, Ctrl+click
# typing into a slider, F12, Ctrl+Q; the result must match the snapshot of the same state.
gw_window_test(window_click_through click_through $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS}
               ${BUILTIN}/urban_stop_and_go.gwscene.json)
# The user's planner in the real window: type K = 1, see the external planner's new plan.
gw_window_test(window_planner_changes_k planner_k $<TARGET_FILE:gwdebug> ${GW_PYTHON}
               ${SMALL_WEIGHTS}                ${BUILTIN}/urban_stop_and_go.gwscene.json)
# Why the plan collides, in the real window: click the collision row (the partner is inspected),
# exclude it, Ctrl+Z.
gw_window_test(window_collision_row_exclude_undo collision_undo $<TARGET_FILE:gwdebug>
               ${SMALL_WEIGHTS} ${BUILTIN}/urban_stop_and_go.gwscene.json)
# Drag the border between the scene view and the right-hand panels; it is kept on restart.
gw_window_test(window_splitter_drag splitter_drag $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS}
               ${BUILTIN}/urban_stop_and_go.gwscene.json)
# Click the first row of an evaluation's per-frame results in the failure finder: its scene opens
# at its frame with the row's settings.
gw_window_test(window_results_jump results_jump $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS} ${BUILTIN}
               ${GW_RESULTS_CSV})
set_tests_properties(window_results_jump PROPERTIES FIXTURES_REQUIRED builtin_per_frame)
# Click a cell of the Sweep panel's tau x K heatmap: its settings apply.
gw_window_test(window_sweep_click sweep_click $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS}
               ${BUILTIN}/urban_stop_and_go.gwscene.json)
gw_window_test(window_closed_loop_click closed_loop_click $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS}
               ${BUILTIN})
