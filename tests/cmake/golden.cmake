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

# gw_add_golden_test(NAME SCENE scene FRAME k [SMOKE] [DIFFERS_FROM other] [ARGS gwdebug options...])
# SCENE names a built-in scene; SCENE_FILE any other, with FIXTURE the test that writes it.
function(gw_add_golden_test name)
  cmake_parse_arguments(G "SMOKE" "SCENE;SCENE_FILE;FIXTURE;FRAME;DIFFERS_FROM" "ARGS" ${ARGN})
  if(GW_SANITIZE AND NOT G_SMOKE)
    return()
  endif()
  set(scene_file ${BUILTIN}/${G_SCENE}.gwscene.json)
  if(G_SCENE_FILE)
    set(scene_file ${G_SCENE_FILE})
  endif()
  if(NOT "--panels" IN_LIST G_ARGS)
    list(PREPEND G_ARGS --panels ${GW_GOLDEN_PANELS})
  endif()
  add_test(NAME golden_${name}
           COMMAND ${GW_GOLDEN_DIR}/check_golden.sh $<TARGET_FILE:gwdebug> ${GW_GOLDEN_DIR}
                   ${GW_GOLDEN_OUT} ${name} ${scene_file} --frame ${G_FRAME}
                   ${G_ARGS})
  set_tests_properties(golden_${name} PROPERTIES LABELS golden)
  if(G_FIXTURE)
    set_tests_properties(golden_${name} PROPERTIES FIXTURES_REQUIRED ${G_FIXTURE})
  endif()
  gw_gl_test(golden_${name})
  if(G_DIFFERS_FROM)
    add_test(NAME golden_${name}_differs_from_${G_DIFFERS_FROM}
             COMMAND ${GW_GOLDEN_DIR}/check_differs.sh $<TARGET_FILE:gwdebug> ${GW_GOLDEN_DIR}
                     ${GW_GOLDEN_OUT} ${name} ${G_DIFFERS_FROM} ${scene_file}
                     --frame ${G_FRAME} ${G_ARGS})
    set_tests_properties(golden_${name}_differs_from_${G_DIFFERS_FROM} PROPERTIES LABELS golden)
    if(G_FIXTURE)
      set_tests_properties(golden_${name}_differs_from_${G_DIFFERS_FROM} PROPERTIES
                           FIXTURES_REQUIRED ${G_FIXTURE})
    endif()
    gw_gl_test(golden_${name}_differs_from_${G_DIFFERS_FROM})
  endif()
endfunction()

# A snapshot error: exit code and one-line message. gw_snapshot_cli_test(NAME [SMOKE] CODE REGEX ARGS...)
function(gw_snapshot_cli_test name)
  cmake_parse_arguments(S "SMOKE" "" "" ${ARGN})
  if(GW_SANITIZE AND NOT S_SMOKE)
    return()
  endif()
  gw_cli_test(${name} ${S_UNPARSED_ARGUMENTS})
  gw_gl_test(cli_${name})
endfunction()

foreach(scene highway_cut_in unprotected_left_turn pedestrian_crossing highway_merge
        overtake_slow_vehicle)
  gw_add_golden_test(${scene} SCENE ${scene} FRAME 20 ARGS --model ${GW_GOLDEN_MODEL})
endforeach()
gw_add_golden_test(urban_stop_and_go SMOKE SCENE urban_stop_and_go FRAME 20 ARGS --model ${GW_GOLDEN_MODEL})
set(BASE SCENE urban_stop_and_go FRAME 20 DIFFERS_FROM urban_stop_and_go)
gw_add_golden_test(radius_6 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --radius 6)
gw_add_golden_test(k_1 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --k 1)
gw_add_golden_test(steps_4 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --steps 4)
gw_add_golden_test(heun ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --solver heun)
gw_add_golden_test(flow_t_half ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --flow-t 0.5)
gw_add_golden_test(select_4 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --select 4)
gw_add_golden_test(exclude_53 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --exclude 53)
gw_add_golden_test(nearest_full ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --strategy nearest --graph full)
gw_add_golden_test(chase SMOKE ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --view chase)
gw_add_golden_test(scene_only ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --panels scene --size 800x600)
# Why the plan fails: the small model's plan hits parked car #56 at frame 31, listed in the
# Collisions panel, drawn in the scene and explained in the failure finder; excluding #56 moves it.
set(COLLISION SCENE urban_stop_and_go FRAME 31)
gw_add_golden_test(collision_explained ${COLLISION} ARGS --model ${GW_GOLDEN_MODEL}
                   --panels scene,collisions,failures)
gw_add_golden_test(collision_exclude_56 ${COLLISION} DIFFERS_FROM collision_explained
                   ARGS --model ${GW_GOLDEN_MODEL} --panels scene,collisions,failures --exclude 56)
# The ego's speed and acceleration over the horizon: the chosen plan, the other modes, the truth.
gw_add_golden_test(kinematics ${COLLISION} ARGS --model ${GW_GOLDEN_MODEL} --panels scene,kinematics)
gw_add_golden_test(kinematics_frame_10 SCENE urban_stop_and_go FRAME 10 DIFFERS_FROM kinematics
                   ARGS --model ${GW_GOLDEN_MODEL} --panels scene,kinematics)
# Parked car #56 over the whole scene: distance, the attention it received, alpha per mode and when
# it was a neighbour; the failure finder's worst frames marked on the timeline.
set(AGENT_VIEW --panels scene,timeline,agent_timeline,failures)
gw_add_golden_test(agent_timeline ${COLLISION} ARGS --model ${GW_GOLDEN_MODEL} --select 56 ${AGENT_VIEW})
gw_add_golden_test(agent_timeline_select_4 ${COLLISION} DIFFERS_FROM agent_timeline
                   ARGS --model ${GW_GOLDEN_MODEL} --select 4 ${AGENT_VIEW})
# Several agents marked at once (Shift+click, a Shift+drag lasso): outlined, named, and one
# Inspector button excludes them all.
set(MARK_VIEW --model ${GW_GOLDEN_MODEL} --panels scene,inspector,collisions)
gw_add_golden_test(marked_agents ${COLLISION} ARGS ${MARK_VIEW} --mark 14 55 56)
gw_add_golden_test(marked_agents_excluded ${COLLISION} DIFFERS_FROM marked_agents
                   ARGS ${MARK_VIEW} --mark 14 55 56 --exclude 14 55 56)
gw_add_golden_test(no_model SCENE urban_stop_and_go FRAME 20 DIFFERS_FROM urban_stop_and_go ARGS --no-model)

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

# Your own planner in the debugger (tests/cmake/planner.cmake has its protocol tests). Live: the
# PyTorch reference with the small model, served as an external planner and nothing loaded in C++;
# K through the planner changes its plan. Its faults: each shows in the scene and the Parameters
# panel with a restart button, never as a crash. Recorded: the reference's outputs written into
# the scene by graphworld.record, shown with no model and no planner.
if(NOT GW_SANITIZE)
  set(SERVE_SMALL "PYTHONPATH=${PROJECT_SOURCE_DIR}/python ${GW_PYTHON} -m graphworld.serve --weights ${GW_GOLDEN_MODEL}")
  set(FAKE_PLANNER "${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/planner/fake_planner.py --mode")
  set(PLANNER_VIEW --panels ${GW_GOLDEN_PANELS},collisions,kinematics)
  gw_add_golden_test(planner_reference SCENE urban_stop_and_go FRAME 31
                     ARGS --no-model --planner ${SERVE_SMALL} ${PLANNER_VIEW})
  gw_add_golden_test(planner_reference_k_1 SCENE urban_stop_and_go FRAME 31
                     DIFFERS_FROM planner_reference
                     ARGS --no-model --planner ${SERVE_SMALL} --k 1 ${PLANNER_VIEW})
  gw_add_golden_test(planner_fault_crash SCENE urban_stop_and_go FRAME 31
                     ARGS --no-model --planner "${FAKE_PLANNER} crash" ${PLANNER_VIEW})
  gw_add_golden_test(planner_fault_hang SCENE urban_stop_and_go FRAME 31
                     ARGS --no-model --planner "${FAKE_PLANNER} hang" --planner-timeout 0.5
                          ${PLANNER_VIEW})
  gw_add_golden_test(planner_fault_nan SCENE urban_stop_and_go FRAME 31
                     ARGS --no-model --planner "${FAKE_PLANNER} nan" ${PLANNER_VIEW})
  gw_add_golden_test(recorded_reference SCENE_FILE ${REC_DIR}/highway_cut_in.gwscene.json
                     FIXTURE recorded_reference FRAME 20
                     ARGS --no-model ${PLANNER_VIEW})
  # Compare: the recording (nearest K = 8) against the model's replan of the same frame with the
  # same weights and settings (the plans coincide), and against the model's defaults (they part).
  set(COMPARE_VIEW --model ${GW_GOLDEN_MODEL} --plan-source recorded --strategy nearest --k 8
                   --panels scene,compare --size 1200x800)
  gw_add_golden_test(compare_recorded_with_model SCENE_FILE ${REC_DIR}/highway_cut_in.gwscene.json
                     FIXTURE recorded_reference FRAME 20 ARGS ${COMPARE_VIEW} --compare-with model)
  gw_add_golden_test(compare_recorded_with_defaults
                     SCENE_FILE ${REC_DIR}/highway_cut_in.gwscene.json FIXTURE recorded_reference
                     FRAME 20 DIFFERS_FROM compare_recorded_with_model
                     ARGS ${COMPARE_VIEW} --compare-with defaults)
  # The split view: the recording on the left, the model's replan with its default (radius)
  # selection on the right; one camera and selection, each side's figures over its picture.
  gw_add_golden_test(split_recorded_vs_model SCENE_FILE ${REC_DIR}/highway_cut_in.gwscene.json
                     FIXTURE recorded_reference FRAME 20
                     ARGS --model ${GW_GOLDEN_MODEL} --plan-source recorded --compare-with model
                          --split --select 2 --panels scene,compare,timeline)
endif()

# Split: K = 1 (the plan hits trimmed #56) beside the defaults' K = 3 (#56 a neighbour).
set(SPLIT_VIEW --model ${GW_GOLDEN_MODEL} --k 1 --select 56 --panels scene,compare,timeline,attention)
gw_add_golden_test(split_k_1_vs_defaults ${COLLISION} ARGS ${SPLIT_VIEW} --split)
gw_add_golden_test(split_k_1_unsplit ${COLLISION} DIFFERS_FROM split_k_1_vs_defaults ARGS ${SPLIT_VIEW})

# A real crowd: nuScenes scene-0061 frame 26 has 121 agents (65 barriers, 71 cones in the scene).
# By default only the ego, the neighbours, the inspected cone #198 and the plan's collision partners
# are named, apart from each other; --all-labels names the crowd near the centre.
if(EXISTS ${GW_SHARED_DATA}/scenarionet)
  set(NUSCENES_0061 SCENE_FILE ${GW_IMPORT_OUT}/scenarionet/nuscenes_scene-0061.gwscene.json
                    FIXTURE imported_scenarionet FRAME 26)
  gw_add_golden_test(declutter_nuscenes_0061 ${NUSCENES_0061}
                     ARGS --model ${GW_GOLDEN_MODEL} --select 198 --panels scene --size 1200x800)
  gw_add_golden_test(all_labels_nuscenes_0061 ${NUSCENES_0061} DIFFERS_FROM declutter_nuscenes_0061
                     ARGS --model ${GW_GOLDEN_MODEL} --select 198 --panels scene --size 1200x800
                          --all-labels)
endif()

# Every panel at the two display sizes users have: a laptop's 1280x720 (tables scroll, the
# collision explanation keeps to two lines, the alpha table keeps its agent column) and a 4K
# monitor's 2560x1440 at content scale 2 (--ui-scale 2: fonts, spacing and the scene's zoom
# doubled), each against its neighbour at another scale.
set(LAYOUT_VIEW ${COLLISION} ARGS --model ${GW_GOLDEN_MODEL} --select 56 --panels all)
gw_add_golden_test(layout_1280x720 ${LAYOUT_VIEW} --size 1280x720)
gw_add_golden_test(layout_1280x720_scale_0_8 ${COLLISION} DIFFERS_FROM layout_1280x720
                   ARGS --model ${GW_GOLDEN_MODEL} --select 56 --panels all --size 1280x720
                        --ui-scale 0.8)
gw_add_golden_test(layout_2560x1440 ${LAYOUT_VIEW} --size 2560x1440 --ui-scale 2)
gw_add_golden_test(layout_2560x1440_scale_1 ${COLLISION} DIFFERS_FROM layout_2560x1440
                   ARGS --model ${GW_GOLDEN_MODEL} --select 56 --panels all --size 2560x1440)

# The attention heatmap at K = 32 on the nuScenes crowd: column labels take turns on four rows.
if(EXISTS ${GW_SHARED_DATA}/scenarionet)
  gw_add_golden_test(attention_k_32_nuscenes_0061 ${NUSCENES_0061}
                     ARGS --model ${GW_GOLDEN_MODEL} --k 32 --radius 30
                          --panels scene,attention,importance)
  gw_add_golden_test(attention_k_8_nuscenes_0061 ${NUSCENES_0061}
                     DIFFERS_FROM attention_k_32_nuscenes_0061
                     ARGS --model ${GW_GOLDEN_MODEL} --k 8 --radius 30
                          --panels scene,attention,importance)
endif()

# F1: every key and mouse action, over the panels.
gw_add_golden_test(help_overlay SCENE urban_stop_and_go FRAME 20 DIFFERS_FROM urban_stop_and_go
                   ARGS --model ${GW_GOLDEN_MODEL} --show-help)

# The failure finder ranked by collisions with agents outside K: with K = 1 the plan still hits
# #56, which was trimmed.
gw_add_golden_test(rank_unseen_collision SCENE urban_stop_and_go FRAME 31
                   DIFFERS_FROM collision_explained
                   ARGS --model ${GW_GOLDEN_MODEL} --k 1 --rank-by unseen-collision
                        --panels scene,collisions,failures)
