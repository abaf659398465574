add_subdirectory(core)
add_subdirectory(app)
# Firmware ELFs for the QEMU boards, built with arm-none-eabi from the host build.
if(NOT FXR_BARE_METAL)
  add_subdirectory(boards)
  add_subdirectory(examples)
endif()
