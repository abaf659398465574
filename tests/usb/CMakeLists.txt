# The GUD protocol layer (hal/usb, fxr_gud_protocol): parsing and validation of everything a
# device sends, with malformed and truncated inputs, and the encodings the host sends.
#
#   usb.*   fxr_usb_tests (pure functions, no device or emulation needed); the flush bands
#           (plain and LZ4, unpacked as a device does) when liblz4 is present
if(NOT TARGET fxr_gud_protocol)
  return()
endif()
add_executable(fxr_usb_tests gud_protocol_test.cpp)
target_link_libraries(fxr_usb_tests PRIVATE fxr_gud_protocol GTest::gtest_main)
if(TARGET fxr_gud_flush)
  target_sources(fxr_usb_tests PRIVATE gud_flush_test.cpp)
  target_link_libraries(fxr_usb_tests PRIVATE fxr_gud_flush)
endif()
gtest_discover_tests(fxr_usb_tests TEST_PREFIX "usb." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS usb TIMEOUT 30)
