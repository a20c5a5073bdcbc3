find_package(benchmark REQUIRED)

# fvp_add_benchmark(<name> <module>): tests/benchmarks/<name>.cpp becomes the
# executable fvp_<name>, built by default but not run by ctest (run it by hand:
# build/tests/benchmarks/fvp_<name>).
function(fvp_add_benchmark name module)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  if(NOT EXISTS ${source})
    return()
  endif()
  add_executable(fvp_${name} ${source})
  target_link_libraries(fvp_${name} PRIVATE fvp::${module} benchmark::benchmark_main)
  fvp_set_warnings(fvp_${name})
endfunction()

fvp_add_benchmark(bench_map map)
fvp_add_benchmark(bench_robot robot)
fvp_add_benchmark(bench_sizing sizing)
fvp_add_benchmark(bench_perception perception)
fvp_add_benchmark(bench_sim sim)
fvp_add_benchmark(bench_planning planning)
