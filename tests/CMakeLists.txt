find_package(GTest REQUIRED)
include(GoogleTest)

# A GoogleTest executable whose tests ctest lists one by one; GW_SOURCE_DIR names the source tree.
function(gw_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gwscenegen GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

gw_add_gtest(gwcore_tests
  core/test_bookmarks.cpp
  core/test_driving_command.cpp
  core/test_dtype.cpp
  core/test_image_compare.cpp
  core/test_oriented_box.cpp
  core/test_planning_metrics.cpp
  core/test_safetensors.cpp
  core/test_scene_fuzz.cpp
  core/test_scene_io.cpp
  core/test_scene_validation.cpp
  eval/test_evaluation.cpp
  eval/test_sweep_grid.cpp
  import/test_commonroad_import.cpp
  nn/test_streamed_product.cpp
)
gw_add_gtest(gwscenes_tests scenes/test_generator.cpp)

# Tests that render through Mesa (EGL or GLX). Mesa's driver keeps two small blocks to the end and
# is unloaded before LeakSanitizer reports, so its stack has no module to suppress by name; in the
# sanitizer build these tests keep address and UB checks but not leak checks (our GL-free code is
# leak-checked by the other suites).
function(gw_gl_test name)
  if(GW_SANITIZE)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endfunction()

# Python writer -> C++ reader.
set(GW_PY_SCENE_DIR ${CMAKE_CURRENT_BINARY_DIR}/python_scene)
add_test(NAME python_writer_writes_scene
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interop/write_python_scene.py ${GW_PY_SCENE_DIR})
set_tests_properties(python_writer_writes_scene PROPERTIES FIXTURES_SETUP python_scene)
add_executable(gwinterop_tests interop/test_python_scene.cpp)
target_link_libraries(gwinterop_tests PRIVATE gwcore GTest::gtest_main)
add_test(NAME cpp_reads_python_scene COMMAND gwinterop_tests)
set_tests_properties(cpp_reads_python_scene PROPERTIES FIXTURES_REQUIRED python_scene
                     ENVIRONMENT GW_PYTHON_SCENE_DIR=${GW_PY_SCENE_DIR})

# Command-line behaviour: exit codes and one-line errors naming the file and field.
function(gw_cli_test name code regex)
  add_test(NAME cli_${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh ${code} ${regex} $<TARGET_FILE:gwdebug> ${ARGN})
endfunction()
set(BUILTIN ${PROJECT_SOURCE_DIR}/scenes/builtin)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad)
gw_cli_test(info_builtin 0 "frames +40 at 0.500 s" info ${BUILTIN}/highway_cut_in.gwscene.json)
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
gw_cli_test(generate_corpus 0 "generated 4/4" generate corpus --count 4 --seed 1000 -o ${CMAKE_CURRENT_BINARY_DIR}/corpus)

# Sources follow the repository's .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE GW_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/app/*.[ch]pp ${PROJECT_SOURCE_DIR}/core/*.[ch]pp
       ${PROJECT_SOURCE_DIR}/viewer/*.[ch]pp ${PROJECT_SOURCE_DIR}/scenes/*.[ch]pp
       ${PROJECT_SOURCE_DIR}/tests/*.[ch]pp)
  add_test(NAME clang_format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${GW_SOURCES})
endif()

gw_add_gtest(gwmodel_tests
  model/test_head_parity.cpp
  model/test_model_weights.cpp
  model/test_neighbour_selection.cpp
  model/test_recorded_features.cpp
  model/test_session.cpp
)
# UI frame-time benchmark (not a test): build/tests/gwui_bench
find_package(benchmark REQUIRED)
add_executable(gwui_bench bench/bench_ui_frame.cpp)
target_link_libraries(gwui_bench PRIVATE gwheadless benchmark::benchmark)
# Layer-kernel benchmark (not a test): build/tests/gwnn_bench
add_executable(gwnn_bench bench/bench_streamed_product.cpp)
target_link_libraries(gwnn_bench PRIVATE gwcore benchmark::benchmark)
target_compile_definitions(gwui_bench PRIVATE GW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

gw_add_gtest(gwviewer_tests viewer/test_mesh_library.cpp viewer/test_persistent_state.cpp)
target_link_libraries(gwviewer_tests PRIVATE gwviewer)

# Its own binary: it replaces malloc to count allocations.
gw_add_gtest(gwalloc_tests model/test_replan_allocations.cpp)

# Full-size parity: the reference writes a fresh fixture (about 250 MB) into the build tree.
set(GW_HEAD_FULL_DIR ${CMAKE_CURRENT_BINARY_DIR}/head_full)
add_test(NAME reference_writes_full_size_fixture
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python
                 ${GW_PYTHON} -m graphworld.make_fixture --size full --out ${GW_HEAD_FULL_DIR})
set_tests_properties(reference_writes_full_size_fixture PROPERTIES FIXTURES_SETUP head_full)
add_executable(gwmodel_full_tests model/test_head_parity_full.cpp)
target_link_libraries(gwmodel_full_tests PRIVATE gwcore GTest::gtest_main)
add_test(NAME cpp_matches_reference_at_full_size COMMAND gwmodel_full_tests)
set_tests_properties(cpp_matches_reference_at_full_size PROPERTIES FIXTURES_REQUIRED head_full
                     ENVIRONMENT GW_HEAD_FULL_DIR=${GW_HEAD_FULL_DIR})
# Its own binary too (it replaces malloc).
add_executable(gwalloc_full_tests model/test_replan_allocations_full.cpp)
target_link_libraries(gwalloc_full_tests PRIVATE gwcore GTest::gtest_main)
add_test(NAME replan_allocates_nothing_at_full_size COMMAND gwalloc_full_tests)
set_tests_properties(replan_allocates_nothing_at_full_size PROPERTIES FIXTURES_REQUIRED head_full
                     ENVIRONMENT GW_HEAD_FULL_DIR=${GW_HEAD_FULL_DIR})

# The module ablations (no ECIG, no WSCP) and the velocity prior: fresh small fixtures from the reference, the same parity
# tests as the committed fixture.
# The demo model's velocity prior rides along with both.
foreach(variant no_ecig no_wscp)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/head_small_${variant})
  add_test(NAME reference_writes_${variant}_fixture
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python
                   ${GW_PYTHON} -m graphworld.make_fixture --size small --variant ${variant}
                   --velocity-prior
                   --scene ${PROJECT_SOURCE_DIR}/scenes/builtin/urban_stop_and_go.gwscene.json
                   --frame 12 --out ${dir})
  set_tests_properties(reference_writes_${variant}_fixture PROPERTIES FIXTURES_SETUP head_${variant})
  add_test(NAME cpp_matches_reference_${variant} COMMAND gwmodel_tests --gtest_filter=HeadParitySmall.*)
  set_tests_properties(cpp_matches_reference_${variant} PROPERTIES FIXTURES_REQUIRED head_${variant}
                       ENVIRONMENT GW_HEAD_SMALL_DIR=${dir})
endforeach()

# The shipped demo model itself, on a built-in frame: every traced tensor against the reference.
set(GW_DEMO_MODEL ${PROJECT_SOURCE_DIR}/assets/models/graphworld-demo.safetensors)
if(EXISTS ${GW_DEMO_MODEL})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/head_demo)
  add_test(NAME reference_writes_demo_model_fixture
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python
                   ${GW_PYTHON} -m graphworld.make_fixture --size small --weights ${GW_DEMO_MODEL}
                   --scene ${PROJECT_SOURCE_DIR}/scenes/builtin/highway_cut_in.gwscene.json
                   --frame 24 --out ${dir})
  set_tests_properties(reference_writes_demo_model_fixture PROPERTIES FIXTURES_SETUP head_demo)
  add_test(NAME cpp_matches_reference_demo_model COMMAND gwmodel_tests --gtest_filter=HeadParitySmall.*)
  set_tests_properties(cpp_matches_reference_demo_model PROPERTIES FIXTURES_REQUIRED head_demo
                       ENVIRONMENT GW_HEAD_SMALL_DIR=${dir})
endif()

set(SMALL_WEIGHTS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/head_small/weights.safetensors)
gw_cli_test(bench_small_model 0 "replan total" bench --model ${SMALL_WEIGHTS} --repeat 3 --warmup 1
            ${BUILTIN}/urban_stop_and_go.gwscene.json)
gw_cli_test(bench_settings 0 "K=5 tau=20.0 S=3 solver=heun strategy=nearest graph=full" bench --model ${SMALL_WEIGHTS}
            --repeat 2 --k 5 --radius 20 --steps 3 --solver heun --strategy nearest --graph full --exclude 2,3
            ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(bench_scene_as_weights 1 "highway_merge.gwscene.json: header: header length" bench
            --model ${BUILTIN}/highway_merge.gwscene.json ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(bench_bad_solver 2 "--solver" bench --model ${SMALL_WEIGHTS} --solver rk4 ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(bench_frame_out_of_range 2 "--frame: 99 is past the last frame" bench --model ${SMALL_WEIGHTS} --frame 99
            ${BUILTIN}/highway_merge.gwscene.json)

# gwdebug eval: tables, sweeps and its errors.
gw_cli_test(eval_model_and_baseline 0 "GraphWorld \\| 40 \\|" eval --quiet --model ${SMALL_WEIGHTS}
            ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(eval_sweep 0 "tau=10 K=8 \\| 40 \\|" eval --quiet --model ${SMALL_WEIGHTS}
            --grid "tau=5,10 K=4,8" --horizons 1,2 ${BUILTIN}/highway_merge.gwscene.json)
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

# gwdebug import on the shared samples (read in place; skipped where ../shared/data is absent).
# The samples live beside the checkout (../shared/data); a clone elsewhere finds them at the
# machine's shared folder. Set GW_SHARED_DATA to point anywhere else.
set(GW_SHARED_DATA "" CACHE PATH "Recorded samples for import tests (default: search)")
if(NOT GW_SHARED_DATA)
  foreach(candidate ${PROJECT_SOURCE_DIR}/../shared/data /work/shared/data)
    if(EXISTS ${candidate}/commonroad AND NOT GW_SHARED_DATA)
      get_filename_component(GW_SHARED_DATA ${candidate} ABSOLUTE)
    endif()
  endforeach()
endif()
set(GW_IMPORT_OUT ${CMAKE_CURRENT_BINARY_DIR}/imported)
if(EXISTS ${GW_SHARED_DATA}/commonroad AND EXISTS ${GW_SHARED_DATA}/scenarionet)
  gw_cli_test(import_commonroad 0 "22 obstacles: car 22" import ${GW_SHARED_DATA}/commonroad/USA_US101-4_1_T-1.xml
              -o ${GW_IMPORT_OUT})
  gw_cli_test(import_commonroad_ego 0 "ego from the planning problem 458, recorded track of obstacle 373|ego from the recorded track of obstacle 373"
              import ${GW_SHARED_DATA}/commonroad/USA_US101-4_1_T-1.xml --ego 373 -o ${GW_IMPORT_OUT}/ego373)
  gw_cli_test(import_scenarionet_folder 0 "waymo_eb4b91b10ca94ff2: 40 frames" import ${GW_SHARED_DATA}/scenarionet
              -o ${GW_IMPORT_OUT})
  gw_cli_test(import_ego_on_pickle 2 "--ego: applies to CommonRoad files only" import
              ${GW_SHARED_DATA}/scenarionet --ego 3 -o ${GW_IMPORT_OUT})
else()
  message(STATUS "import tests on recorded data skipped: no ../shared/data found")
endif()
find_package(tinyxml2 REQUIRED)
target_link_libraries(gwcore_tests PRIVATE tinyxml2::tinyxml2)
target_compile_definitions(gwcore_tests PRIVATE GW_SHARED_DATA_DIR="${GW_SHARED_DATA}")
set(GW_CODE_PICKLE ${CMAKE_CURRENT_BINARY_DIR}/runs_code.pkl)
add_test(NAME python_writes_code_pickle
         COMMAND ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_code_pickle.py ${GW_CODE_PICKLE})
set_tests_properties(python_writes_code_pickle PROPERTIES FIXTURES_SETUP code_pickle)
gw_cli_test(import_pickle_that_runs_code 1 "runs_code.pkl: pickle names posix.system, which a scenario does not need"
            import ${GW_CODE_PICKLE} -o ${GW_IMPORT_OUT}/bad)
set_tests_properties(cli_import_pickle_that_runs_code PROPERTIES FIXTURES_REQUIRED code_pickle)
gw_cli_test(import_unknown_type 2 "unknown file type \\(expected .pkl" import ${BAD}/truncated.gwscene.json
            -o ${GW_IMPORT_OUT}/bad)
gw_cli_test(import_missing 2 "nowhere.xml: no such file or folder" import nowhere.xml -o ${GW_IMPORT_OUT}/bad)
gw_cli_test(import_malformed_xml 1 "bad_scene.xml: not well-formed XML" import ${BAD}/bad_scene.xml
            -o ${GW_IMPORT_OUT}/bad)

# The training command end to end on the built-in scenes (one epoch per stage), then the C++ side
# reads and evaluates what it wrote.
set(GW_TINY_MODEL ${CMAKE_CURRENT_BINARY_DIR}/tiny_model/weights.safetensors)
add_test(NAME python_trains_tiny_model
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python
                 ${GW_PYTHON} -m graphworld.train --corpus ${BUILTIN} --out ${GW_TINY_MODEL}
                 --epochs1 1 --epochs2 1 --batch 32 --max-agents 8)
set_tests_properties(python_trains_tiny_model PROPERTIES FIXTURES_SETUP tiny_model
                     PASS_REGULAR_EXPRESSION "stage 2 epoch 1/1: loss .*wrote")
add_test(NAME python_train_without_scenes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 1 "eval: no .gwscene.json files"
                 ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python ${GW_PYTHON}
                 -m graphworld.train --corpus ${CMAKE_CURRENT_SOURCE_DIR}/eval --out ${CMAKE_CURRENT_BINARY_DIR}/never.safetensors)
gw_cli_test(info_trained_model 0 "epochs_stage1 +1" info ${GW_TINY_MODEL})
gw_cli_test(eval_trained_model 0 "GraphWorld \\| 40 \\|" eval --quiet --model ${GW_TINY_MODEL}
            ${BUILTIN}/highway_merge.gwscene.json)
set_tests_properties(cli_info_trained_model cli_eval_trained_model PROPERTIES FIXTURES_REQUIRED tiny_model)

# The PyTorch reference's own unit tests (losses, probe, zero rows).
add_test(NAME python_reference_unit_tests
         COMMAND ${CMAKE_COMMAND} -E env GW_SHARED_DATA=${GW_SHARED_DATA}
                 ${GW_PYTHON} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python -v)

# Golden-image tests of the headless snapshot (tests/golden, regenerate with
# tools/update-goldens.sh). Every picture uses the committed small model so that the goldens do
# not change when the demo model is retrained.
set(GW_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/golden)
set(GW_GOLDEN_OUT ${CMAKE_CURRENT_BINARY_DIR}/golden)
set(GW_GOLDEN_MODEL ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/head_small/weights.safetensors)
# gw_add_golden_test(NAME SCENE scene FRAME k [DIFFERS_FROM other] [ARGS gwdebug options...])
function(gw_add_golden_test name)
  cmake_parse_arguments(G "" "SCENE;FRAME;DIFFERS_FROM" "ARGS" ${ARGN})
  add_test(NAME golden_${name}
           COMMAND ${GW_GOLDEN_DIR}/check_golden.sh $<TARGET_FILE:gwdebug> ${GW_GOLDEN_DIR}
                   ${GW_GOLDEN_OUT} ${name} ${BUILTIN}/${G_SCENE}.gwscene.json --frame ${G_FRAME}
                   ${G_ARGS})
  set_tests_properties(golden_${name} PROPERTIES LABELS golden)
  gw_gl_test(golden_${name})
  if(G_DIFFERS_FROM)
    add_test(NAME golden_${name}_differs_from_${G_DIFFERS_FROM}
             COMMAND ${GW_GOLDEN_DIR}/check_differs.sh $<TARGET_FILE:gwdebug> ${GW_GOLDEN_DIR}
                     ${GW_GOLDEN_OUT} ${name} ${G_DIFFERS_FROM} ${BUILTIN}/${G_SCENE}.gwscene.json
                     --frame ${G_FRAME} ${G_ARGS})
    set_tests_properties(golden_${name}_differs_from_${G_DIFFERS_FROM} PROPERTIES LABELS golden)
    gw_gl_test(golden_${name}_differs_from_${G_DIFFERS_FROM})
  endif()
endfunction()

foreach(scene highway_cut_in unprotected_left_turn pedestrian_crossing highway_merge
        urban_stop_and_go overtake_slow_vehicle)
  gw_add_golden_test(${scene} SCENE ${scene} FRAME 20 ARGS --model ${GW_GOLDEN_MODEL})
endforeach()
set(BASE SCENE urban_stop_and_go FRAME 20 DIFFERS_FROM urban_stop_and_go)
gw_add_golden_test(radius_6 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --radius 6)
gw_add_golden_test(k_1 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --k 1)
gw_add_golden_test(steps_4 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --steps 4)
gw_add_golden_test(heun ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --solver heun)
gw_add_golden_test(flow_t_half ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --flow-t 0.5)
gw_add_golden_test(select_4 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --select 4)
gw_add_golden_test(exclude_53 ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --exclude 53)
gw_add_golden_test(nearest_full ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --strategy nearest --graph full)
gw_add_golden_test(chase ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --view chase)
gw_add_golden_test(scene_only ${BASE} ARGS --model ${GW_GOLDEN_MODEL} --panels scene --size 800x600)
gw_add_golden_test(no_model SCENE urban_stop_and_go FRAME 20 DIFFERS_FROM urban_stop_and_go ARGS --no-model)

# Snapshot errors: exit codes and one-line messages.
gw_cli_test(snapshot_bad_model 1 "header length .* truncated or not a safetensors file"
            ${BUILTIN}/highway_cut_in.gwscene.json --model ${BUILTIN}/highway_cut_in.gwscene.json
            --snapshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png)
gw_cli_test(snapshot_bad_scene 1 "truncated.gwscene.json: not valid JSON" ${BAD}/truncated.gwscene.json
            --snapshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png)
gw_cli_test(snapshot_frame_out_of_range 2 "--frame: 99 is past the last frame \\(39\\)"
            ${BUILTIN}/highway_cut_in.gwscene.json --snapshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png --frame 99)
gw_cli_test(snapshot_bad_size 2 "--size: must be WIDTHxHEIGHT" ${BUILTIN}/highway_cut_in.gwscene.json
            --snapshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png --size 12x9000)
gw_cli_test(snapshot_bad_flow_t 2 "--flow-t" ${BUILTIN}/highway_cut_in.gwscene.json
            --snapshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png --flow-t 1.5)
gw_cli_test(snapshot_unknown_agent 2 "--select: no agent with track id 999 in frame 20"
            ${BUILTIN}/highway_cut_in.gwscene.json --snapshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png --select 999)
gw_cli_test(snapshot_bad_frames 2 "--frames: 5:80 is not A:B" ${BUILTIN}/highway_cut_in.gwscene.json
            --frames 5:80 --out ${CMAKE_CURRENT_BINARY_DIR}/frames)
gw_cli_test(snapshot_unknown_view 2 "--view" ${BUILTIN}/highway_cut_in.gwscene.json
            --snapshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png --view top)
gw_cli_test(snapshot_missing_golden 3 "no golden image.+the candidate is"
            ${BUILTIN}/highway_cut_in.gwscene.json --no-model --snapshot ${CMAKE_CURRENT_BINARY_DIR}/cand.png
            --compare ${CMAKE_CURRENT_BINARY_DIR}/no-such-golden.png)
gw_cli_test(snapshot_params_without_model 2 "model parameters given but no model"
            ${BUILTIN}/highway_cut_in.gwscene.json --no-model --k 4 --snapshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png)
add_test(NAME cli_snapshot_no_egl
         COMMAND ${CMAKE_COMMAND} -E env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 1 "no EGL display" $<TARGET_FILE:gwdebug>
                 ${BUILTIN}/highway_cut_in.gwscene.json --no-model --snapshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png)
# The window under Xvfb draws what the snapshot draws.
add_test(NAME window_matches_snapshot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_window_matches_snapshot.sh
                 $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/window
                 ${BUILTIN}/pedestrian_crossing.gwscene.json --model ${GW_GOLDEN_MODEL} --frame 14
                 --select 37 --radius 9)
gw_gl_test(window_matches_snapshot)
# A new user's first minute in the real window, driven by xdotool: keys, a table row, Ctrl+click
# typing into a slider, F12, Ctrl+Q; the result must match the snapshot of the same state.
add_test(NAME window_click_through
         COMMAND timeout 300 xvfb-run -a -s "-screen 0 1600x900x24"
                 ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/window/click_through.py
                 $<TARGET_FILE:gwdebug> ${SMALL_WEIGHTS} ${BUILTIN}/urban_stop_and_go.gwscene.json
                 ${CMAKE_CURRENT_BINARY_DIR}/click_through)
gw_gl_test(window_click_through)
# Same inputs, same bytes.
add_test(NAME snapshot_is_deterministic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_deterministic.sh $<TARGET_FILE:gwdebug>
                 ${CMAKE_CURRENT_BINARY_DIR}/determinism ${BUILTIN}/pedestrian_crossing.gwscene.json
                 --model ${GW_GOLDEN_MODEL} --frame 12 --select 37)
gw_gl_test(snapshot_is_deterministic)
foreach(t snapshot_bad_model snapshot_bad_scene snapshot_frame_out_of_range snapshot_bad_size
        snapshot_bad_flow_t snapshot_unknown_agent snapshot_bad_frames snapshot_unknown_view
        snapshot_missing_golden snapshot_params_without_model)
  gw_gl_test(cli_${t})
endforeach()
