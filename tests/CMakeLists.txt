find_package(GTest REQUIRED)
include(GoogleTest)

# fvp_add_module_tests(<module> [extra link targets...]): one test executable
# per module from tests/<module>/*_test.cpp, each TEST a ctest test.
function(fvp_add_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target fvp_${module}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE fvp::${module} ${ARGN} GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    FVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FVP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  fvp_set_warnings(${target})
  gtest_discover_tests(${target} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

fvp_add_module_tests(core)
fvp_add_module_tests(io opencv_imgcodecs)
fvp_add_module_tests(map)
fvp_add_module_tests(robot)
fvp_add_module_tests(sizing)
fvp_add_module_tests(perception)
fvp_add_module_tests(sim apriltag::apriltag)  # tests detect the rendered tag
fvp_add_module_tests(planning)
fvp_add_module_tests(experiment)

add_subdirectory(integration)
if(FVP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
