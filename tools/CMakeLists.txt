# Shared command-line plumbing of the tools (argument parsing, exit codes,
# per-folder progress); not installed, not part of the library API.
add_library(fvp_tool_support STATIC cli.cpp)
target_include_directories(fvp_tool_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fvp_tool_support PUBLIC fvp::core)
fvp_set_warnings(fvp_tool_support)

# One thin main per stage (docs/design.md#modules), each linked to its module.
fvp_add_tool(fvp-info io)
fvp_add_tool(fvp-sim-scene sim)
fvp_add_tool(fvp-sim-capture sim)
fvp_add_tool(fvp-segment perception)
fvp_add_tool(fvp-disparity perception)
fvp_add_tool(fvp-target perception)
fvp_add_tool(fvp-workspace robot)
fvp_add_tool(fvp-map map perception)
fvp_add_tool(fvp-plan planning)
fvp_add_tool(fvp-run sim)
fvp_add_tool(fvp-step planning)
fvp_add_tool(fvp-register sizing)
fvp_add_tool(fvp-associate sizing)
fvp_add_tool(fvp-size sizing)
fvp_add_tool(fvp-eval sizing)
fvp_add_tool(fvp-experiment experiment)
