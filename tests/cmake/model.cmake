# The C++ head against the PyTorch reference: the committed small fixture is in gwmodel_tests;
# here the fixtures the reference writes (cached per version of python/, see cached_fixture.sh).

# Full size (about 250 MB).
set(GW_HEAD_FULL_DIR ${CMAKE_CURRENT_BINARY_DIR}/head_full)
gw_reference_fixture(full_size ${GW_HEAD_FULL_DIR} --size full)
# Release only: the parity at full size is numbers (39 s under the sanitizers, on CI's critical
# path); the small-size parity and the full-size allocation test keep the sanitizers' memory checks.
if(NOT GW_SANITIZE)
  add_executable(gwmodel_full_tests model/test_head_parity_full.cpp)
  target_link_libraries(gwmodel_full_tests PRIVATE gwcore GTest::gtest_main)
  gw_add_gtest_binary_test(cpp_matches_reference_at_full_size gwmodel_full_tests)
  set_tests_properties(cpp_matches_reference_at_full_size PROPERTIES FIXTURES_REQUIRED
                       head_full_size ENVIRONMENT GW_HEAD_FULL_DIR=${GW_HEAD_FULL_DIR})
endif()
# Its own binary too (it replaces malloc).
add_executable(gwalloc_full_tests model/test_replan_allocations_full.cpp)
target_link_libraries(gwalloc_full_tests PRIVATE gwcore GTest::gtest_main)
gw_add_gtest_binary_test(replan_allocates_nothing_at_full_size gwalloc_full_tests)
set_tests_properties(replan_allocates_nothing_at_full_size PROPERTIES FIXTURES_REQUIRED head_full_size
                     ENVIRONMENT GW_HEAD_FULL_DIR=${GW_HEAD_FULL_DIR})

# The module ablations (no ECIG, no WSCP), with the demo model's velocity prior riding along:
# fresh small fixtures, the same parity tests as the committed fixture.
# The demo model's recipe (anchor plans, plan queries attending to alpha ⊙ Q'_motion, a plan score
# head, traffic lights in the map encoding) with and without both modules.
foreach(variant no_ecig no_wscp plan_selection plan_selection_neither)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/head_small_${variant})
  if(variant STREQUAL "plan_selection")
    set(args --variant full --plan-selection --map-signals)
  elseif(variant STREQUAL "plan_selection_neither")
    set(args --variant neither --plan-selection --map-signals)
  else()
    set(args --variant ${variant})
  endif()
  gw_reference_fixture(${variant} ${dir} --size small ${args} --velocity-prior
                       --scene ${BUILTIN}/urban_stop_and_go.gwscene.json --frame 12)
  add_test(NAME cpp_matches_reference_${variant} COMMAND gwmodel_tests --gtest_filter=HeadParitySmall.*)
  set_tests_properties(cpp_matches_reference_${variant} PROPERTIES FIXTURES_REQUIRED head_${variant}
                       ENVIRONMENT GW_HEAD_SMALL_DIR=${dir})
endforeach()

# The shipped demo model itself, on a built-in frame: every traced tensor against the reference.
set(GW_DEMO_MODEL ${PROJECT_SOURCE_DIR}/assets/models/graphworld-demo.safetensors)
if(EXISTS ${GW_DEMO_MODEL})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/head_demo)
  gw_reference_fixture(demo_model ${dir} --size small --weights ${GW_DEMO_MODEL}
                       --scene ${BUILTIN}/urban_stop_and_go.gwscene.json --frame 12)
  add_test(NAME cpp_matches_reference_demo_model COMMAND gwmodel_tests --gtest_filter=HeadParitySmall.*)
  set_tests_properties(cpp_matches_reference_demo_model PROPERTIES FIXTURES_REQUIRED head_demo_model
                       ENVIRONMENT GW_HEAD_SMALL_DIR=${dir})
endif()
