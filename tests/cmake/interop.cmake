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
