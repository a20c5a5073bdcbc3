option(FVP_WERROR "Treat compiler warnings as errors" OFF)

function(fvp_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    $<$<BOOL:${FVP_WERROR}>:-Werror>)
endfunction()
