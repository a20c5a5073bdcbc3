# libFuzzer targets, one per reader (docs/input-limits.md), built by the fuzz
# preset (clang, FVP_FUZZ=ON, ASan + UBSan). scripts/fuzz.sh runs them on the
# seed corpora in corpus/<target>/.
function(fvp_add_fuzzer name source)
  cmake_parse_arguments(ARG "" "" "LIBS;DEFINES" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  fvp_set_warnings(${name})
endfunction()

foreach(reader IN ITEMS camera_info pose pose_list attention ground_truth scene planner_config)
  set(call_camera_info fvp::readCameraInfo)
  set(call_pose fvp::readPose)
  set(call_pose_list fvp::readPoseList)
  set(call_attention fvp::readAttention)
  set(call_ground_truth fvp::readGroundTruth)
  set(call_scene fvp::sim::readScene)
  set(call_planner_config fvp::loadPlannerConfig)
  # fvp::sim for readScene: the planning library does not link the simulator.
  fvp_add_fuzzer(fuzz_${reader} fuzz_yaml_formats.cpp LIBS fvp::planning fvp::sim
    DEFINES "FVP_FUZZ_READER=${call_${reader}}")
endforeach()
fvp_add_fuzzer(fuzz_tables fuzz_tables.cpp LIBS fvp::planning)
fvp_add_fuzzer(fuzz_raster fuzz_raster.cpp LIBS fvp::io)
fvp_add_fuzzer(fuzz_octree fuzz_octree.cpp LIBS fvp::map fvp::robot)
fvp_add_fuzzer(fuzz_urdf fuzz_urdf.cpp LIBS fvp::robot)
fvp_add_fuzzer(fuzz_joint_limits fuzz_joint_limits.cpp LIBS fvp::robot)
