# The driving score (docs/driving-score.md) against the independent Python reference
# (python/pdmscore), frame by frame: constant velocity, the human and PDM-Closed.
# Release only: the Python side is the same under the sanitizers, and gwscore_tests runs the C++ there.
if(GW_SANITIZE)
  return()
endif()
set(GW_COMPARE_SCORE ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/compare_driving_score.py)
add_test(NAME score_matches_python_builtin
         COMMAND ${GW_COMPARE_SCORE} $<TARGET_FILE:gwdebug>
                 ${BUILTIN}/urban_stop_and_go.gwscene.json --max-frames 6)
# The imported shared scenes: nuScenes' lanes and connectors, Waymo's lane graph. The human must
# stay on the drivable area the importer built.
gw_shared_data_test(score_matches_python_imported ${GW_COMPARE_SCORE} $<TARGET_FILE:gwdebug>
                    ${GW_IMPORT_OUT}/scenarionet --max-frames 1 --human-dac 0.95)
set_tests_properties(score_matches_python_imported PROPERTIES FIXTURES_REQUIRED imported_scenarionet)
