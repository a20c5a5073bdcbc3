cmake_minimum_required(VERSION 3.22)
project(fvp VERSION 0.1.0 DESCRIPTION "Fruitlet viewpoint planner and sizing" LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Shared libraries keep heavy private dependencies (Embree, OMPL, Ceres) out of
# the link line of a consumer that only wants, say, fvp::sizing.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(FVP_BUILD_TESTS "Build the tests" ON)
option(FVP_BUILD_BENCHMARKS "Build the Google Benchmark benchmarks" ON)
option(FVP_FUZZ "Build the libFuzzer targets (clang; see the fuzz preset)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(FVP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fvp)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(Warnings)
include(Sanitizers)
include(FvpModule)

# Every dependency of the modules (docs/design.md#modules), all from Debian packages.
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(embree 3 REQUIRED)
find_package(apriltag REQUIRED)
find_package(octomap REQUIRED)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
if(NOT TARGET ompl::ompl)  # OMPL 1.5 sets variables only
  add_library(ompl::ompl INTERFACE IMPORTED)
  target_include_directories(ompl::ompl INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl::ompl INTERFACE ${OMPL_LIBRARIES})
endif()
find_package(Ceres REQUIRED)
find_package(Boost REQUIRED COMPONENTS graph)

add_subdirectory(src)
add_subdirectory(tools)

install(DIRECTORY include/fvp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fvp)

get_property(FVP_MODULES GLOBAL PROPERTY FVP_MODULES)
set(FVP_MODULE_FINDS "")
foreach(module IN LISTS FVP_MODULES)
  get_property(finds GLOBAL PROPERTY FVP_MODULE_FIND_${module})
  string(APPEND FVP_MODULE_FINDS "set(fvp_${module}_find \"${finds}\")\n")
endforeach()
configure_package_config_file(cmake/fvpConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fvpConfig.cmake INSTALL_DESTINATION ${FVP_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fvpConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fvpConfig.cmake ${PROJECT_BINARY_DIR}/fvpConfigVersion.cmake
  DESTINATION ${FVP_INSTALL_CMAKEDIR})

if(FVP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The `fvp` Python package (pybind11; option FVP_PYTHON, on when pybind11 is found).
add_subdirectory(python)

if(FVP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
