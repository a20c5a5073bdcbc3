# The `fvp` Python package: a pybind11 extension (fvp/_fvp) binding the library,
# with a thin __init__.py, type stubs and py.typed around it.
#
# The interpreter is Debian's /usr/bin/python3 unless Python_EXECUTABLE is
# given: pybind11-dev and python3-numpy are built for it, while a python3
# earlier on PATH (pyenv, a venv) may have no NumPy or no headers.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the fvp extension")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
option(FVP_PYTHON "Build the fvp Python extension (needs pybind11-dev, python3-numpy)"
       ${pybind11_FOUND})
if(NOT FVP_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "FVP_PYTHON is ON but pybind11 was not found (Debian: pybind11-dev)")
endif()
pybind11_find_import(numpy REQUIRED)

# Where `cmake --install` puts the package: <prefix>/lib/python3/dist-packages/fvp,
# the folder Debian's python3 reads (/usr/lib/python3/dist-packages for /usr).
set(FVP_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Install folder of the fvp Python package, relative to the prefix")
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/fvp)

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation (a slow, noisy link) and no stripping.
pybind11_add_module(fvp_python NO_EXTRAS ${binding_sources})
target_link_libraries(fvp_python PRIVATE fvp::fvp opencv_imgproc)
target_compile_definitions(fvp_python PRIVATE FVP_VERSION="${PROJECT_VERSION}")
fvp_set_warnings(fvp_python)
# GCC 12 sees Eigen's moved-from temporary in pybind11's Eigen type caster
# (pybind11/eigen/matrix.h, `value = Type(...)`) as maybe-uninitialized: a
# false positive in system headers, instantiated here.
target_compile_options(fvp_python PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
file(RELATIVE_PATH lib_from_package /${FVP_PYTHON_INSTALL_DIR}/fvp /${CMAKE_INSTALL_LIBDIR})
set_target_properties(fvp_python PROPERTIES
  OUTPUT_NAME _fvp
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  INSTALL_RPATH "$ORIGIN/${lib_from_package}")

# The pure-Python part, copied next to the extension so that the build tree's
# python/ folder is importable as it is (PYTHONPATH=<build>/python).
set(package_files __init__.py __init__.pyi sim.pyi py.typed)
foreach(file IN LISTS package_files)
  configure_file(fvp/${file} ${package_dir}/${file} COPYONLY)
  install(FILES fvp/${file} DESTINATION ${FVP_PYTHON_INSTALL_DIR}/fvp)
endforeach()
install(TARGETS fvp_python LIBRARY DESTINATION ${FVP_PYTHON_INSTALL_DIR}/fvp)

if(FVP_BUILD_TESTS)
  # One ctest test per tests/test_*.py (unittest), with the build's package and tools.
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test IN LISTS python_tests)
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python.${name} COMMAND ${Python_EXECUTABLE} -B ${test}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};FVP_TOOLS=${PROJECT_BINARY_DIR}/tools;FVP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  add_test(NAME python.install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install.sh ${PROJECT_BINARY_DIR}
                   ${Python_EXECUTABLE} ${FVP_PYTHON_INSTALL_DIR})
  set_tests_properties(python.install PROPERTIES LABELS python)
endif()
