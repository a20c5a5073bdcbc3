option(FVP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(FVP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer: every object is instrumented for coverage; the fuzz targets link
# the fuzzer's main (tests/fuzz). Needs clang.
if(FVP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
