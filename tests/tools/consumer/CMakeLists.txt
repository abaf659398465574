# A project that builds fxr as a subproject (add_subdirectory, as FetchContent does): fxr's
# warnings must not be errors in it (FXR_WARNINGS_AS_ERRORS defaults to OFF when fxr is not
# the top-level project). Configured by the test tools.consumer_inherits_no_werror.
cmake_minimum_required(VERSION 3.25)
project(fxr_consumer LANGUAGES C CXX)
set(FXR_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(FXR_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
add_subdirectory(${FXR_SOURCE_DIR} fxr)
get_directory_property(options DIRECTORY ${FXR_SOURCE_DIR} COMPILE_OPTIONS)
if(FXR_WARNINGS_AS_ERRORS OR "-Werror" IN_LIST options)
  message(FATAL_ERROR "a consumer of fxr inherits -Werror: FXR_WARNINGS_AS_ERRORS="
                      "${FXR_WARNINGS_AS_ERRORS}, compile options ${options}")
endif()
get_target_property(core_options fxr_core INTERFACE_COMPILE_OPTIONS)
if(core_options AND "-Werror" IN_LIST core_options)
  message(FATAL_ERROR "fxr_core passes -Werror to its users: ${core_options}")
endif()
message(STATUS "fxr as a subproject: FXR_WARNINGS_AS_ERRORS=${FXR_WARNINGS_AS_ERRORS}, "
               "no -Werror in ${options}")
