# Fuzz targets (README.md here; keep the list in step with fuzz_targets.sh). Each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput.
#   FXR_FUZZ=ON (preset `fuzz`, clang): fuzz_<name> links libFuzzer; target fxr_fuzzers
#                builds them all, run_fuzzers.sh runs them.
#   otherwise:   fuzz_<name>_replay links replay_main.cpp and the CTest fuzz.<name> replays
#                corpus/<name>/ (the seed corpus and saved findings) in every build.
set(fxr_fuzz_targets triangle_list scene_file mesh_import mipi_dbi_firmware panel_emulator
                     gud_protocol raster_core run_config mipi_dbi_loader image_file
                     gltf_import)
set(fxr_fuzz_libs_triangle_list fxr_cli_inputs)
set(fxr_fuzz_libs_scene_file fxr_scene)
set(fxr_fuzz_libs_mesh_import fxr_scene)
set(fxr_fuzz_libs_mipi_dbi_firmware fxr_mipi_dbi_firmware)
set(fxr_fuzz_libs_panel_emulator fxr_panel_emulators)
set(fxr_fuzz_libs_gud_protocol fxr_gud_protocol)
set(fxr_fuzz_libs_raster_core fxr_core)
set(fxr_fuzz_libs_run_config fxr_cli_inputs)
set(fxr_fuzz_libs_mipi_dbi_loader fxr_panel_emulators)
set(fxr_fuzz_libs_image_file fxr_host_sim)
set(fxr_fuzz_libs_gltf_import fxr_scene)

if(FXR_FUZZ)
  add_custom_target(fxr_fuzzers)
endif()
foreach(name IN LISTS fxr_fuzz_targets)
  if(FXR_FUZZ)
    set(exe fuzz_${name})
    add_executable(${exe} ${name}_fuzz.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fxr_fuzzers ${exe})
  else()
    set(exe fuzz_${name}_replay)
    add_executable(${exe} ${name}_fuzz.cpp replay_main.cpp)
    add_test(NAME fuzz.${name} COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    # lsan.supp: a leak inside libassimp on refused files (README.md), for the debug preset.
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120 ENVIRONMENT
                         "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE ${fxr_fuzz_libs_${name}})
endforeach()

# Core bugs found by fuzzing, as (disabled) failing tests: core_findings_test.cpp.
if(NOT FXR_FUZZ)
  add_executable(fxr_core_findings_tests core_findings_test.cpp)
  target_link_libraries(fxr_core_findings_tests PRIVATE fxr_core GTest::gtest_main)
  gtest_discover_tests(fxr_core_findings_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60)
endif()
