option(FVP_WERROR "Treat compiler warnings as errors" OFF)

# Under the sanitizers GCC's -Wmaybe-uninitialized fires inside instrumented
# library code it cannot see through (copies of a disengaged
# std::optional<Eigen::Transform>, std::regex); the uninstrumented release
# build keeps the warning, as an error, for the same sources.
function(fvp_set_warnings target)
  set(sanitized_gcc $<AND:$<BOOL:${FVP_SANITIZE}>,$<CXX_COMPILER_ID:GNU>>)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    $<$<BOOL:${FVP_WERROR}>:-Werror>
    $<${sanitized_gcc}:-Wno-maybe-uninitialized>)
endfunction()
