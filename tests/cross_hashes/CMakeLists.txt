# Cross-target frame hashes: the frame set of frame_set.hpp (built-in scenes x output formats
# x band heights, a generated triangle list, and the reference's frames) hashed and compared
# with frame_hashes.txt, which is committed. The armhf and aarch64 presets run the same test
# under qemu-user, so every target agrees with the committed x86-64 values.
#
#   cross_hashes.*           the comparison, one case per frame source
#   fxr_print_cross_hashes   writes the file (see print_cross_hashes.cpp)
add_library(fxr_cross_frame_set STATIC frame_set.cpp)
target_include_directories(fxr_cross_frame_set PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fxr_cross_frame_set PUBLIC fxr_cli)

add_executable(fxr_print_cross_hashes print_cross_hashes.cpp)
target_link_libraries(fxr_print_cross_hashes PRIVATE fxr_cross_frame_set)

add_executable(fxr_cross_hashes_test cross_hashes_test.cpp)
target_link_libraries(fxr_cross_hashes_test PRIVATE fxr_cross_frame_set GTest::gtest_main)
target_compile_definitions(fxr_cross_hashes_test PRIVATE
  FXR_CROSS_HASHES_FILE="${CMAKE_CURRENT_SOURCE_DIR}/frame_hashes.txt")
gtest_discover_tests(fxr_cross_hashes_test TEST_PREFIX "cross_hashes." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS cross_hashes)
