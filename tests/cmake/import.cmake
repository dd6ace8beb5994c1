# gwdebug import on the shared samples (read in place; shown as skipped where they are absent,
# see GW_SHARED_DATA in tests/CMakeLists.txt).
set(GW_IMPORT_OUT ${CMAKE_CURRENT_BINARY_DIR}/imported)
# --force: a second ctest run in the same tree finds these scenes from the first.
gw_shared_data_cli_test(import_commonroad 0 "22 obstacles: car 22" import
                        ${GW_SHARED_DATA}/commonroad/USA_US101-4_1_T-1.xml -o ${GW_IMPORT_OUT} --force)
set_tests_properties(cli_import_commonroad PROPERTIES FIXTURES_SETUP imported_commonroad)
# Its one frame has no ego future: nothing the driving score can take.
gw_shared_data_cli_test(bench_score_frame_without_future 1
                        "USA_US101-4_1_T-1.gwscene.json: no frame with the 4 s of logged future the score needs"
                        bench --score ${GW_IMPORT_OUT}/USA_US101-4_1_T-1.gwscene.json)
set_tests_properties(cli_bench_score_frame_without_future PROPERTIES FIXTURES_REQUIRED
                                                                  imported_commonroad)
gw_shared_data_cli_test(import_commonroad_ego 0 "ego from the planning problem 458, recorded track of obstacle 373|ego from the recorded track of obstacle 373"
                        import ${GW_SHARED_DATA}/commonroad/USA_US101-4_1_T-1.xml --ego 373
                        -o ${GW_IMPORT_OUT}/ego373 --force)
# The ScenarioNet imports are Python's work (numpy, shapely) with a scene check at the end: the
# Release tree runs them; the sanitizer tree checks the C++ side with the stand-in importer below.
if(NOT GW_SANITIZE)
  gw_shared_data_cli_test(import_scenarionet_folder 0 "waymo_eb4b91b10ca94ff2: 40 frames" import
                          ${GW_SHARED_DATA}/scenarionet -o ${GW_IMPORT_OUT}/scenarionet --force)
  set_tests_properties(cli_import_scenarionet_folder PROPERTIES FIXTURES_SETUP imported_scenarionet)
  # The user's scenes are never replaced without --force, nor by another input of the same run.
  gw_shared_data_test(cli_import_keeps_existing_scenes ${CMAKE_CURRENT_SOURCE_DIR}/cli/import_twice.sh
                      $<TARGET_FILE:gwdebug> ${CMAKE_CURRENT_BINARY_DIR}/import_twice ${GW_SHARED_DATA})
endif()
gw_shared_data_cli_test(import_ego_on_pickle 2 "--ego: applies to CommonRoad files only" import
                        ${GW_SHARED_DATA}/scenarionet --ego 3 -o ${GW_IMPORT_OUT})
# What the Python importer writes is checked by the scene rules before any of it reaches -o: an
# importer that writes a scene `gwdebug info` would refuse imports nothing.
set(GW_REFUSED_IMPORT ${CMAKE_CURRENT_BINARY_DIR}/refused_import)
add_test(NAME cli_import_checks_scenes_before_writing
         COMMAND ${CMAKE_COMMAND} -E env GW_PYTHON=${CMAKE_CURRENT_SOURCE_DIR}/import/fake_importer.sh
                 GW_BAD_SCENE=${BAD}/duplicate_id.gwscene.json
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 1
                 "refused_import/duplicate_id.gwscene.json: frames\\[1\\].agents\\[1\\].id: duplicate track id 4 .*nothing was imported"
                 $<TARGET_FILE:gwdebug> import ${CMAKE_CURRENT_BINARY_DIR}/runs_code.pkl
                 -o ${GW_REFUSED_IMPORT})
set_tests_properties(cli_import_checks_scenes_before_writing PROPERTIES FIXTURES_REQUIRED code_pickle)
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
