# GoogleTest suites of the C++ code: core, scenes, model, viewer (no GL), and the benchmarks.
gw_add_gtest(gwcore_tests
  check/test_check_report.cpp
  core/test_bookmarks.cpp
  core/test_driving_command.cpp
  core/test_dtype.cpp
  core/test_image_compare.cpp
  core/test_input_file.cpp
  core/test_json_input.cpp
  core/test_oriented_box.cpp
  core/test_output_file.cpp
  core/test_planning_metrics.cpp
  core/test_collision_explanation.cpp
  core/test_recorded_plan.cpp
  core/test_recorded_trace.cpp
  core/test_settings_history.cpp
  core/test_kinematics.cpp
  core/test_safetensors.cpp
  core/test_scene_fuzz.cpp
  core/test_scene_io.cpp
  core/test_scene_validation.cpp
  eval/test_confidence.cpp
  eval/test_evaluation.cpp
  eval/test_run_store.cpp
  eval/test_run_spec.cpp
  eval/test_sweep_run.cpp
  eval/test_sweep_grid.cpp
  import/test_commonroad_import.cpp
  nn/test_streamed_product.cpp
)
find_package(tinyxml2 REQUIRED)
target_link_libraries(gwcore_tests PRIVATE tinyxml2::tinyxml2)
# Built as one translation unit, the suite inlines Eigen's AVX-512 transpose, inside which GCC 12
# warns falsely that the intrinsics' own temporaries are uninitialised (as in the library, see
# core/CMakeLists.txt).
target_compile_options(gwcore_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized>)

gw_add_gtest(gwscenes_tests scenes/test_generator.cpp scenes/test_clutter.cpp)

# The map, the NAVSIM simulation and the driving score.
gw_add_gtest(gwscore_tests
  score/test_savitzky_golay.cpp
  score/test_comfort.cpp
  score/test_pdm_scorer.cpp
  score/test_pdm_closed.cpp
  score/test_driving_score.cpp
  score/test_road_map_queries.cpp
  closedloop/test_closed_loop.cpp
)

gw_add_gtest(gwmodel_tests
  model/test_head_parity.cpp
  model/test_model_config.cpp
  model/test_model_weights.cpp
  model/test_neighbour_selection.cpp
  model/test_recorded_features.cpp
  model/test_session.cpp
  model/test_failure_rankings.cpp
  model/test_plan_attention.cpp
  model/test_partner_roles.cpp
)

gw_add_gtest(gwviewer_tests viewer/test_mesh_library.cpp viewer/test_persistent_state.cpp
             viewer/test_file_actions.cpp viewer/test_palette.cpp viewer/test_label_layout.cpp
             viewer/test_layout.cpp viewer/test_agent_picking.cpp viewer/test_eval_results.cpp
             viewer/test_sweep_store.cpp viewer/test_settings_round_trip.cpp
             ${PROJECT_SOURCE_DIR}/app/inference_options.cpp ENVIRONMENT GW_PYTHON=${GW_PYTHON})
# The round trip covers the command line too (app/inference_options.cpp, CLI11).
target_include_directories(gwviewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(gwviewer_tests PRIVATE gwviewer CLI11::CLI11)

# Its own binary: it replaces malloc to count allocations.
gw_add_gtest(gwalloc_tests model/test_replan_allocations.cpp)

# Benchmarks (not tests; built on request, `cmake --build build --target gwui_bench gwnn_bench`,
# and not with the sanitizers): build/tests/gwui_bench (UI frame time), build/tests/gwnn_bench
# (layer kernel).
if(GW_SANITIZE)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(gwui_bench EXCLUDE_FROM_ALL bench/bench_ui_frame.cpp)
target_link_libraries(gwui_bench PRIVATE gwheadless gw_test_paths benchmark::benchmark)
add_executable(gwnn_bench EXCLUDE_FROM_ALL bench/bench_streamed_product.cpp)
target_link_libraries(gwnn_bench PRIVATE gwcore benchmark::benchmark)
add_executable(gwclosedloop_bench EXCLUDE_FROM_ALL bench/bench_closed_loop.cpp)
target_link_libraries(gwclosedloop_bench PRIVATE gwcore benchmark::benchmark)
