# Golden-image tests of the headless snapshot (tests/golden, regenerate with
# tools/update-goldens.sh), and the snapshot's errors. Every picture uses the committed small model
# so that the goldens do not change when the demo model is retrained. The sanitizer build runs the
# ones marked SMOKE only: every GL test there repeats the Release build's check of the same
# drawing code, at several times the cost.
set(GW_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/golden)
set(GW_GOLDEN_OUT ${CMAKE_CURRENT_BINARY_DIR}/golden)
set(GW_GOLDEN_MODEL ${SMALL_WEIGHTS})
# The panels of the golden pictures, named, so that a panel added to the registry later does not
# move them (each tile keeps its place, see viewer/layout.hpp); a new panel gets its own goldens.
set(GW_GOLDEN_PANELS timeline,scene,parameters,inspector,attention,importance,world_state,metrics,compare,failures,bookmarks)

# The goldens are one screenshot suite, tests/golden/suite.json, run by `gwdebug check` (the same
# runner any user's CI uses; docs/cli.md). Each case is its own ctest test, golden_NAME, which also
# checks the case's differs_from proof: its picture must not match the other case's golden. Tags:
# smoke (the sanitizer build runs only these), needs:FIXTURE (a ctest fixture writes its inputs),
# shared-data (inputs imported from ../shared/data), planner (an external planner process).
set(GW_SUITE ${GW_GOLDEN_DIR}/suite.json)
set(GW_SUITE_VARS --var BUILTIN=${BUILTIN} --var SMALL_MODEL=${GW_GOLDEN_MODEL}
    --var BUILD_TESTS=${CMAKE_CURRENT_BINARY_DIR} --var TESTS=${CMAKE_CURRENT_SOURCE_DIR}
    --var PYTHON=${GW_PYTHON} --var PYTHON_DIR=${PROJECT_SOURCE_DIR}/python)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GW_SUITE})
file(READ ${GW_SUITE} GW_SUITE_JSON)
string(JSON GW_SUITE_CASES LENGTH "${GW_SUITE_JSON}" cases)
math(EXPR GW_SUITE_LAST "${GW_SUITE_CASES} - 1")
foreach(i RANGE ${GW_SUITE_LAST})
  string(JSON name GET "${GW_SUITE_JSON}" cases ${i} name)
  string(JSON ntags ERROR_VARIABLE no_tags LENGTH "${GW_SUITE_JSON}" cases ${i} tags)
  set(tags "")
  if(NOT no_tags AND ntags GREATER 0)
    math(EXPR last_tag "${ntags} - 1")
    foreach(t RANGE ${last_tag})
      string(JSON tag GET "${GW_SUITE_JSON}" cases ${i} tags ${t})
      list(APPEND tags ${tag})
    endforeach()
  endif()
  if(GW_SANITIZE AND NOT "smoke" IN_LIST tags)
    continue()
  endif()
  if("shared-data" IN_LIST tags)
    gw_shared_data_test(golden_${name} ${GW_GOLDEN_DIR}/check_case.sh $<TARGET_FILE:gwdebug>
                        ${GW_SUITE} ${name} ${GW_GOLDEN_OUT} ${GW_SUITE_VARS})
  else()
    add_test(NAME golden_${name}
             COMMAND ${GW_GOLDEN_DIR}/check_case.sh $<TARGET_FILE:gwdebug> ${GW_SUITE} ${name}
                     ${GW_GOLDEN_OUT} ${GW_SUITE_VARS})
  endif()
  set_tests_properties(golden_${name} PROPERTIES LABELS golden)
  foreach(tag IN LISTS tags)
    if(tag MATCHES "^needs:(.+)$")
      set_property(TEST golden_${name} APPEND PROPERTY FIXTURES_REQUIRED ${CMAKE_MATCH_1})
    endif()
  endforeach()
  gw_gl_test(golden_${name})
endforeach()

# A snapshot error: exit code and one-line message. gw_snapshot_cli_test(NAME [SMOKE] CODE REGEX ARGS...)
function(gw_snapshot_cli_test name)
  cmake_parse_arguments(S "SMOKE" "" "" ${ARGN})
  if(GW_SANITIZE AND NOT S_SMOKE)
    return()
  endif()
  gw_cli_test(${name} ${S_UNPARSED_ARGUMENTS})
  gw_gl_test(cli_${name})
endfunction()

set(BAD_PNG ${CMAKE_CURRENT_BINARY_DIR}/bad.png)
gw_snapshot_cli_test(snapshot_bad_model SMOKE 1 "header length .* truncated or not a safetensors file"
                     ${BUILTIN}/highway_cut_in.gwscene.json --model ${BUILTIN}/highway_cut_in.gwscene.json
                     --snapshot ${BAD_PNG})
gw_snapshot_cli_test(snapshot_bad_scene SMOKE 1 "truncated.gwscene.json: not valid JSON"
                     ${BAD}/truncated.gwscene.json --snapshot ${BAD_PNG})
gw_snapshot_cli_test(snapshot_frame_out_of_range 2 "--frame: 99 is past the last frame \\(39\\)"
                     ${BUILTIN}/highway_cut_in.gwscene.json --snapshot ${BAD_PNG} --frame 99)
gw_snapshot_cli_test(snapshot_bad_size 2 "--size: must be WIDTHxHEIGHT" ${BUILTIN}/highway_cut_in.gwscene.json
                     --snapshot ${BAD_PNG} --size 12x9000)
gw_snapshot_cli_test(snapshot_bad_flow_t 2 "--flow-t" ${BUILTIN}/highway_cut_in.gwscene.json
                     --snapshot ${BAD_PNG} --flow-t 1.5)
gw_snapshot_cli_test(snapshot_unknown_agent 2 "--select: no agent with track id 999 in frame 20"
                     ${BUILTIN}/highway_cut_in.gwscene.json --snapshot ${BAD_PNG} --select 999)
gw_snapshot_cli_test(snapshot_bad_frames 2 "--frames: 5:80 is not A:B" ${BUILTIN}/highway_cut_in.gwscene.json
                     --frames 5:80 --out ${CMAKE_CURRENT_BINARY_DIR}/frames)
gw_snapshot_cli_test(snapshot_unknown_view 2 "--view" ${BUILTIN}/highway_cut_in.gwscene.json
                     --snapshot ${BAD_PNG} --view top)
gw_snapshot_cli_test(snapshot_missing_golden 3 "no golden image.+the candidate is"
                     ${BUILTIN}/highway_cut_in.gwscene.json --no-model --snapshot ${CMAKE_CURRENT_BINARY_DIR}/cand.png
                     --compare ${CMAKE_CURRENT_BINARY_DIR}/no-such-golden.png)
gw_snapshot_cli_test(snapshot_params_without_model 2 "model parameters given but no model"
                     ${BUILTIN}/highway_cut_in.gwscene.json --no-model --k 4 --snapshot ${BAD_PNG})
add_test(NAME cli_snapshot_no_egl
         COMMAND ${CMAKE_COMMAND} -E env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 1 "no EGL display" $<TARGET_FILE:gwdebug>
                 ${BUILTIN}/highway_cut_in.gwscene.json --no-model --snapshot ${BAD_PNG})

# Same inputs, same bytes.
add_test(NAME snapshot_is_deterministic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_deterministic.sh $<TARGET_FILE:gwdebug>
                 ${CMAKE_CURRENT_BINARY_DIR}/determinism ${BUILTIN}/pedestrian_crossing.gwscene.json
                 --model ${GW_GOLDEN_MODEL} --frame 12 --select 37)
gw_gl_test(snapshot_is_deterministic)
gw_snapshot_cli_test(snapshot_mark_unknown_agent 2 "--mark: no agent with track id 9999 in frame 20"
                     ${BUILTIN}/highway_cut_in.gwscene.json --mark 9999 --snapshot ${BAD_PNG})
gw_snapshot_cli_test(snapshot_ui_scale_out_of_range 2 "--ui-scale: Value 9 not in range 0.5"
                     ${BUILTIN}/highway_cut_in.gwscene.json --ui-scale 9 --snapshot ${BAD_PNG})
gw_snapshot_cli_test(snapshot_unknown_panel 2 "--panels: no panel named 'bogus' \\(panels: timeline,scene,"
                     ${BUILTIN}/highway_cut_in.gwscene.json --panels scene,bogus --snapshot ${BAD_PNG})

# The recorded scene of eval.cmake in the window's drawing code without a model: the recorded
# plan is the plan source (Scene and Collisions panels).
gw_snapshot_cli_test(snapshot_recorded_only SMOKE 0 "wrote .*recorded_only.png"
                     ${GW_RECORDED_DIR}/recorded_cv.gwscene.json --no-model --frame 3
                     --snapshot ${GW_RECORDED_DIR}/recorded_only.png)
set_tests_properties(cli_snapshot_recorded_only PROPERTIES FIXTURES_REQUIRED recorded_scene)

# A generated corpus scene with clutter (a works zone beside the ego, pavement pedestrians,
# detection noise and false positives) for the clutter golden.
add_test(NAME generator_writes_clutter_scene
         COMMAND $<TARGET_FILE:gwdebug> generate corpus -o ${CMAKE_CURRENT_BINARY_DIR}/clutter
                 --count 1 --seed 7016)
set_tests_properties(generator_writes_clutter_scene PROPERTIES FIXTURES_SETUP clutter_scene)

# The per-frame results the failure finder's goldens (results_*) and window test open.
set(GW_RESULTS_CSV ${CMAKE_CURRENT_BINARY_DIR}/builtin_per_frame.csv)
add_test(NAME eval_writes_builtin_per_frame
         COMMAND $<TARGET_FILE:gwdebug> eval --quiet --model ${SMALL_WEIGHTS} ${BUILTIN}
                 --grid "tau=6,12 K=1,3" --per-frame ${GW_RESULTS_CSV})
set_tests_properties(eval_writes_builtin_per_frame PROPERTIES FIXTURES_SETUP builtin_per_frame)
# The same with NAVSIM's driving score: the failure finder ranked by PDMS (results_ranked_by_pdms,
# not a smoke golden: the sanitizer tree has no use for it).
if(NOT GW_SANITIZE)
add_test(NAME eval_writes_builtin_driving_scores
         COMMAND $<TARGET_FILE:gwdebug> eval --quiet --model ${SMALL_WEIGHTS} ${BUILTIN}
                 --score navsim --baseline pdm-closed
                 --per-frame ${CMAKE_CURRENT_BINARY_DIR}/builtin_driving_scores.csv)
set_tests_properties(eval_writes_builtin_driving_scores PROPERTIES FIXTURES_SETUP
                                                                   builtin_driving_scores)
endif()
gw_snapshot_cli_test(snapshot_rank_by_sub_score_needs_results 2
                     "^error: --rank-by: nc ranks an evaluation's results: needs --results FILE.csv from eval --score navsim --per-frame"
                     ${BUILTIN}/highway_merge.gwscene.json --snapshot out.png --rank-by nc)
gw_snapshot_cli_test(snapshot_score_focus_unknown 2 "--score-focus"
                     ${BUILTIN}/highway_merge.gwscene.json --snapshot out.png --score-focus xyz)
gw_snapshot_cli_test(snapshot_results_not_per_frame 1
                     "highway_merge.gwscene.json: line 1: not a per-frame file of gwdebug eval"
                     ${BUILTIN}/highway_merge.gwscene.json --snapshot out.png
                     --results ${BUILTIN}/highway_merge.gwscene.json)

# gwdebug check for anyone's CI: a 3-case suite with a deliberate mismatch; its JUnit XML and HTML
# report, a missing golden, --update, the suite's errors. Release only: it renders a dozen
# pictures, half a minute under the sanitizers, whose suite parsing fuzz_snapshot_suite covers.
if(NOT GW_SANITIZE)
  add_test(NAME check_suite_junit_and_html_reports
           COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check/check_suite_reports.py
                   $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/check_suite ${BUILTIN}
                   ${GW_GOLDEN_MODEL} ${GW_GOLDEN_DIR})
  gw_gl_test(check_suite_junit_and_html_reports)
endif()
gw_cli_test(check_missing_suite 1 "nowhere.json: " check nowhere.json)
gw_cli_test(check_bad_var 2 "--var: expected NAME=VALUE, found 'novalue'" check
            ${GW_SUITE} --var novalue)
gw_cli_test(check_no_case_with_tag 2 "--tag: no case of .*suite.json has these tags" check
            ${GW_SUITE} --tag nope ${GW_SUITE_VARS})
gw_cli_test(check_unknown_case 2 "--case: no case 'nope' in" check ${GW_SUITE} --case nope
            ${GW_SUITE_VARS})
# The Sweep panel's --sweep: its errors.
gw_snapshot_cli_test(snapshot_sweep_one_axis 2 "--sweep: expected two settings"
                     ${BUILTIN}/highway_merge.gwscene.json --snapshot ${BAD_PNG} --sweep "tau=4,6")
gw_snapshot_cli_test(snapshot_sweep_bad_value 2 "--sweep: grid: tau: 'x' is not a number"
                     ${BUILTIN}/highway_merge.gwscene.json --snapshot ${BAD_PNG}
                     --sweep "tau=4,x K=1")
gw_snapshot_cli_test(snapshot_sweep_bad_scope 2 "--sweep-scope: all not in \\{frame,scene\\}"
                     ${BUILTIN}/highway_merge.gwscene.json --snapshot ${BAD_PNG}
                     --sweep "tau=4,6 K=1" --sweep-scope all)
gw_snapshot_cli_test(snapshot_sweep_without_model 2 "--sweep: needs a model"
                     ${BUILTIN}/highway_merge.gwscene.json --snapshot ${BAD_PNG} --no-model
                     --sweep "tau=4,6 K=1")
