# The compact banded mesh renderer (firmware/core/include/fxr/banded_mesh.hpp): byte identity
# with the full-frame draw_shaded_mesh, the golden hashes through it, and its 16 KB budget.
# Registered under the prefix "banded.".
if(NOT TARGET fxr_golden_set)
  message(STATUS "tests/banded: skipped, the golden set is not part of this build")
  return()
endif()

add_executable(fxr_banded_tests banded_mesh_test.cpp)
target_link_libraries(fxr_banded_tests PRIVATE fxr_golden_set fxr_scene fxr_core GTest::gtest_main)
gtest_discover_tests(fxr_banded_tests TEST_PREFIX "banded." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS banded)
