find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)  # Eigen's multi-threaded matrix products

# What the tests run hot: the scene and tensor readers, the network, metrics, simulation and
# scoring loops.
set(GW_CORE_COMPUTE_SOURCES
  src/dtype.cpp
  src/json_input.cpp
  src/input_file.cpp
  src/safetensors.cpp
  src/scene_json.cpp
  src/oriented_box.cpp
  src/scene.cpp
  src/scene_validation.cpp
  src/nn/activations.cpp
  src/nn/streamed_product.cpp
  src/nn/row_ops.cpp
  src/nn/gru_cell.cpp
  src/nn/layer_norm.cpp
  src/nn/linear.cpp
  src/nn/mlp.cpp
  src/nn/multihead_attention.cpp
  src/model/encoders.cpp
  src/model/graphworld_head.cpp
  src/model/model_inputs.cpp
  src/model/plan_attention.cpp
  src/model/neighbour_selection.cpp
  src/model/recorded_features.cpp
  src/metrics/planning_metrics.cpp
  src/metrics/collision_explanation.cpp
  src/metrics/kinematics.cpp
  src/sim/vehicle.cpp
  src/sim/lqr_tracker.cpp
  src/sim/kinematic_bicycle.cpp
  src/sim/tracked_simulation.cpp
  src/sim/idm_policy.cpp
  src/sim/relative_angle.cpp
  src/score/savitzky_golay.cpp
  src/score/comfort.cpp
  src/score/ego_box.cpp
  src/score/logged_ego.cpp
  src/score/score_reasons.cpp
  src/score/driving_score.cpp
  src/closedloop/log_replay.cpp
  src/closedloop/idm_agents.cpp
  src/closedloop/closed_loop_planner.cpp
  src/closedloop/simulation.cpp
  src/closedloop/closed_loop_score.cpp
)
# Files, formats, orchestration, and the Boost.Geometry map code.
set(GW_CORE_PLUMBING_SOURCES
  src/driving_command.cpp
  src/load_error.cpp
  src/output_file.cpp
  src/scene_summary.cpp
  src/model/model_config.cpp
  src/model/model_weights.cpp
  src/model/model_summary.cpp
  src/model/flop_count.cpp
  src/image/png_io.cpp
  src/image/image_compare.cpp
  src/debug/agent_roles.cpp
  src/debug/bookmarks.cpp
  src/debug/closed_loop_job.cpp
  src/debug/driving_score_view.cpp
  src/debug/failure_ranking.cpp
  src/debug/frame_planner.cpp
  src/debug/frame_series.cpp
  src/debug/recorded_plan.cpp
  src/debug/recorded_trace.cpp
  src/debug/plan_queue.cpp
  src/debug/session.cpp
  src/debug/settings_history.cpp
  src/planner/child_process.cpp
  src/planner/external_planner.cpp
  src/planner/planner_protocol.cpp
  src/check/check_report.cpp
  src/check/snapshot_suite.cpp
  src/eval/driving_scores.cpp
  src/eval/closed_loop_eval.cpp
  src/eval/closed_loop_unit.cpp
  src/eval/confidence.cpp
  src/eval/evaluation.cpp
  src/eval/frame_result.cpp
  src/eval/partner_roles.cpp
  src/eval/per_frame_csv.cpp
  src/eval/run_merge.cpp
  src/eval/run_spec.cpp
  src/eval/run_store.cpp
  src/eval/report.cpp
  src/eval/result_ranking.cpp
  src/eval/sweep_grid.cpp
  src/eval/sweep_run.cpp
  src/import/commonroad_import.cpp
  src/import/commonroad_road.cpp
  src/import/importer.cpp
  src/settings/settings_io.cpp
  src/map/coverage_grid.cpp
  src/map/geometry.cpp
  src/map/path.cpp
  src/map/road_map.cpp
  src/map/tiled_polygons.cpp
  src/score/observation.cpp
  src/score/pdm_scorer.cpp
  src/score/pdm_closed.cpp
  src/closedloop/run_scene.cpp
  src/closedloop/run_summary.cpp
)
# The sanitizer tree checks logic, not speed: there the plumbing builds at -O0 (in half the time
# of -O1) as an object library inside gwcore, and only the numerics, which the tests run hot,
# stay at -O1. One library either way.
if(GW_SANITIZE)
  add_library(gwcore_plumbing OBJECT ${GW_CORE_PLUMBING_SOURCES})
  target_compile_options(gwcore_plumbing PRIVATE -O0)
  add_library(gwcore STATIC ${GW_CORE_COMPUTE_SOURCES} $<TARGET_OBJECTS:gwcore_plumbing>)
  set(GW_CORE_PARTS gwcore gwcore_plumbing)
else()
  add_library(gwcore STATIC ${GW_CORE_COMPUTE_SOURCES} ${GW_CORE_PLUMBING_SOURCES})
  set(GW_CORE_PARTS gwcore)
endif()
include(${PROJECT_SOURCE_DIR}/cmake/generate_model_schema.cmake)
gw_generate_model_schema(${PROJECT_SOURCE_DIR}/python/graphworld/model_schema.json
                         ${CMAKE_CURRENT_BINARY_DIR}/generated/gw/model/model_schema.hpp)
include(${PROJECT_SOURCE_DIR}/cmake/generate_settings_schema.cmake)
gw_generate_settings_schema(${PROJECT_SOURCE_DIR}/python/gwscene/settings_schema.json
                            ${CMAKE_CURRENT_BINARY_DIR}/generated/gw/settings/settings_schema.hpp)
find_package(Threads REQUIRED)
find_package(tinyxml2 REQUIRED)  # the CommonRoad importer
find_package(Boost 1.74 REQUIRED)  # Boost.Geometry (header-only): the map's polygons
foreach(part ${GW_CORE_PARTS})
  # Eigen aligns its heap blocks to the widest vector the build targets: 16 bytes for plain
  # x86-64. The product kernel loads AVX-512 vectors chosen at run time, and a load that straddles
  # two cache lines costs about a fifth of its speed, so every heap block is cache-line aligned
  # whatever the target (PUBLIC: all code that shares Eigen objects must agree).
  target_compile_definitions(${part} PUBLIC EIGEN_MAX_ALIGN_BYTES=64)
  target_include_directories(${part} PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated PRIVATE src)
  target_link_libraries(${part} PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen OpenMP::OpenMP_CXX
                        Threads::Threads PRIVATE stb tinyxml2::tinyxml2 Boost::headers)
  # Boost 1.74's geometry includes headers Boost itself has deprecated; their notes are not ours.
  target_compile_definitions(${part} PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)
  # GCC 12 reports false -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen is
  # inlined with -march=native; every other warning stays on.
  target_compile_options(${part} PUBLIC $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  gw_unity(${part} 8)
  if(GW_FUZZ_TARGETS)
    target_compile_options(${part} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  # The headers nearly every file parses (Eigen, nlohmann::json, the standard library), once a
  # build and part.
  target_precompile_headers(${part} PRIVATE <Eigen/Core> <nlohmann/json.hpp> <algorithm> <cmath>
                            <filesystem> <map> <memory> <set> <string> <vector>)
endforeach()
if(GW_SANITIZE)
  # Boost.Geometry's overlay templates make these the slowest files under the sanitizers; each
  # builds on its own, so that no unity file holds two of them.
  set_source_files_properties(
    src/map/coverage_grid.cpp src/map/geometry.cpp src/map/road_map.cpp src/map/tiled_polygons.cpp
    src/score/observation.cpp src/score/pdm_closed.cpp src/score/pdm_scorer.cpp
    src/import/commonroad_road.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
