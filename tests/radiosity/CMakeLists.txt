# The radiosity bake (tools/radiosity, `fxr bake`). Registered under the prefix
# "radiosity." (ctest -R '^radiosity\.').
#   patches_test            subdivision counts, areas, welding, budgets
#   form_factor_test        form factors against closed forms, closed-box row sums
#   solver_test             progressive refinement: residuals, cap, energy balance
#   bake_output_test        vertex averaging, PLY bytes, the scene's emission key, run_bake
#   visibility_test         the any-hit query of the visibility rays = closest hit
#   hemicube_test           the hemicube on the core's z-buffer: closed forms, box rows, rays
add_executable(fxr_radiosity_tests
  radiosity_test_support.cpp
  patches_test.cpp
  form_factor_test.cpp
  solver_test.cpp
  bake_output_test.cpp
  visibility_test.cpp
  hemicube_test.cpp)
target_include_directories(fxr_radiosity_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fxr_radiosity_tests PRIVATE
  FXR_SCENE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/tools/scene/examples")
target_link_libraries(fxr_radiosity_tests PRIVATE fxr_radiosity fxr_cli GTest::gtest_main)
gtest_discover_tests(fxr_radiosity_tests TEST_PREFIX "radiosity." DISCOVERY_TIMEOUT 60
                     NO_PRETTY_VALUES PROPERTIES LABELS radiosity)
