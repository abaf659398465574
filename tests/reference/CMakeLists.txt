# The floating-point reference against the fixed-point core (the numeric contract,
# docs/contract.md), and the comparison library. Registered under the prefix "reference."
# (ctest -R '^reference\.'); the corpus is in corpus.cpp.
#   compare_library_test    fxr_compare itself: known differences give known counts
#   reference_self_test     the reference alone: snapping, fill rule, exact attributes, formats
#   formats_contract_test   the core's pixel formats against the reference's formulas
#   raster_contract_test    core vs reference on identical snapped inputs: 0 coverage
#                           mismatches, colour and D16 depth within 1 LSB
#   vertex_stage_test       the vertex stage's measured error bounds
#   stage_report_test       the stage-by-stage scene report (text, JSON, verdict)
#   raycast_test            the ray caster: tie rule, BVH invariants, BVH = brute force
#   visibility_compare_test core z-buffer vs ray casting: built-in scenes, planted faults
#   raytrace_test           the ray tracer: the core's Phong frame without occluders, hard shadows
#   blend_contract_test     blending: the rounded blend over all 256^3 inputs, frames of exact
#                           triangles equal to the reference byte for byte (rule 14)
find_package(nlohmann_json CONFIG REQUIRED)  # Debian: nlohmann-json3-dev (JSON report checks)

add_executable(fxr_reference_tests
  corpus.cpp
  compare_library_test.cpp
  reference_self_test.cpp
  formats_contract_test.cpp
  raster_contract_test.cpp
  vertex_stage_test.cpp
  stage_report_test.cpp
  colour_models_test.cpp
  raycast_test.cpp
  visibility_compare_test.cpp
  raytrace_test.cpp
  raytrace_secondary_test.cpp
  raytrace_soft_shadow_test.cpp
  blend_contract_test.cpp)
target_include_directories(fxr_reference_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The documents whose tables vertex_stage_test checks against the shared bounds.
target_compile_definitions(fxr_reference_tests PRIVATE FXR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fxr_reference_tests PRIVATE fxr_compare fxr_reference fxr_scene fxr_core
                                                  nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(fxr_reference_tests TEST_PREFIX "reference." DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
                     PROPERTIES LABELS reference)
