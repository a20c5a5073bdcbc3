# Tool-level tests: shell scripts run against the built tools (common.bash is
# their shared preamble, not a test).
# fvp_add_script_test(<name>): tests/integration/<name>.sh with the build and
# source folders as arguments.
function(fvp_add_script_test name)
  add_test(NAME integration.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # Exit 77: the script cannot run on this machine (it prints why); ctest skips it.
  set_tests_properties(integration.${name} PROPERTIES LABELS integration SKIP_RETURN_CODE 77)
endfunction()

file(GLOB scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sh)
foreach(script IN LISTS scripts)
  get_filename_component(name ${script} NAME_WE)
  fvp_add_script_test(${name})
endforeach()
