# fvp_add_module(NAME PUBLIC <targets...> PRIVATE <targets...>)
#
# One library per module: sources are src/<name>/*.cpp, the public API is
# include/fvp/<name>/. A module with no sources yet is an INTERFACE library so
# that every target exists from the start. Each module is installed with its own
# export set so that find_package(fvp COMPONENTS sizing) loads only what sizing
# needs.
function(fvp_add_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE;FIND" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  set(target fvp_${name})
  if(sources)
    add_library(${target} ${sources})
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
    target_compile_features(${target} PUBLIC cxx_std_17)
    fvp_set_warnings(${target})
    set_target_properties(${target} PROPERTIES
      OUTPUT_NAME fvp_${name} EXPORT_NAME ${name}
      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${ARG_PUBLIC})
    target_compile_features(${target} INTERFACE cxx_std_17)
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  endif()
  add_library(fvp::${name} ALIAS ${target})
  install(TARGETS ${target} EXPORT fvp-${name}-targets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT fvp-${name}-targets NAMESPACE fvp::
    DESTINATION ${FVP_INSTALL_CMAKEDIR})
  # What the package config must find before loading this module's targets.
  set_property(GLOBAL APPEND PROPERTY FVP_MODULES ${name})
  set_property(GLOBAL PROPERTY FVP_MODULE_FIND_${name} "${ARG_FIND}")
endfunction()

# fvp_add_tool(NAME <module>...): tools/NAME.cpp linked to the fvp::<module>s,
# if the source exists yet.
function(fvp_add_tool name)
  set(source ${PROJECT_SOURCE_DIR}/tools/${name}.cpp)
  if(NOT EXISTS ${source})
    return()
  endif()
  add_executable(${name} ${source})
  list(TRANSFORM ARGN PREPEND fvp:: OUTPUT_VARIABLE modules)
  target_link_libraries(${name} PRIVATE ${modules} fvp_tool_support)
  fvp_set_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
