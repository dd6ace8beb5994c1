# The PyTorch side alone: the reference's unit tests and the training command end to end on the
# built-in scenes (one epoch per stage), whose output the C++ side then reads and evaluates.
if(NOT GW_PYTHON_ONLY_TESTS)
  return()
endif()

# python/ as an installable distribution: pip install -e in a venv, offline, imports from /.
add_test(NAME python_package_installs_editable
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/check_editable_install.sh ${GW_PYTHON}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/editable_install)

add_test(NAME python_reference_unit_tests
         COMMAND ${GW_PYTHON} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python -v)
# The ScenarioNet importer against the recorded sample pickles (skipped, saying so, without them).
gw_shared_data_test(python_scenarionet_samples ${CMAKE_COMMAND} -E env GW_SHARED_DATA=${GW_SHARED_DATA}
                    ${GW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/shared_data_scenarionet.py -v)

set(GW_TINY_MODEL ${CMAKE_CURRENT_BINARY_DIR}/tiny_model/weights.safetensors)
# Three of the built-in scenes: the command end to end, not the model's quality, is under test.
set(GW_TINY_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/tiny_corpus)
file(MAKE_DIRECTORY ${GW_TINY_CORPUS})
foreach(name highway_merge urban_stop_and_go pedestrian_crossing)
  file(CREATE_LINK ${BUILTIN}/${name}.gwscene.json ${GW_TINY_CORPUS}/${name}.gwscene.json SYMBOLIC)
endforeach()
add_test(NAME python_trains_tiny_model
         COMMAND ${CMAKE_COMMAND} -E env GW_EXPECT_TIMEOUT=600
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 0 "^wrote .*tiny_model/weights.safetensors"
                 ${GW_PYTHON_ENV} ${GW_PYTHON} -m graphworld.train --corpus ${GW_TINY_CORPUS}
                 --out ${GW_TINY_MODEL} --epochs1 1 --epochs2 1 --batch 32 --max-agents 8)
set_tests_properties(python_trains_tiny_model PROPERTIES FIXTURES_SETUP tiny_model)
add_test(NAME python_train_without_scenes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 1 "eval: no .gwscene.json files"
                 ${GW_PYTHON_ENV} ${GW_PYTHON} -m graphworld.train
                 --corpus ${CMAKE_CURRENT_SOURCE_DIR}/eval --out ${CMAKE_CURRENT_BINARY_DIR}/never.safetensors)
gw_cli_test(info_trained_model 0 "epochs_stage1 +1" info ${GW_TINY_MODEL})
gw_cli_test(eval_trained_model 0 "GraphWorld \\| 40 \\|" eval --quiet --model ${GW_TINY_MODEL}
            ${BUILTIN}/highway_merge.gwscene.json)
set_tests_properties(cli_info_trained_model cli_eval_trained_model PROPERTIES FIXTURES_REQUIRED tiny_model)
