# The modules of docs/design.md#modules, in dependency order (the package config
# relies on that order). FIND lists the packages whose types appear in a
# module's public headers: a consumer of the installed package needs those.
fvp_add_module(core
  PUBLIC Eigen3::Eigen yaml-cpp
  FIND Eigen3 yaml-cpp)
fvp_add_module(io
  PUBLIC fvp::core opencv_core
  PRIVATE yaml-cpp opencv_imgcodecs opencv_imgproc
  FIND OpenCV)
fvp_add_module(map
  PUBLIC fvp::core octomap Threads::Threads
  PRIVATE yaml-cpp
  FIND octomap Threads)
fvp_add_module(robot
  PUBLIC fvp::core octomap
  PRIVATE urdfdom::urdfdom_model fcl ompl::ompl yaml-cpp Threads::Threads
  FIND octomap)
fvp_add_module(perception
  PUBLIC fvp::io opencv_imgproc opencv_calib3d
  PRIVATE apriltag::apriltag yaml-cpp
  FIND OpenCV)
# Sizing lifts its centroids with perception's (one definition for both).
fvp_add_module(sizing
  PUBLIC fvp::io fvp::perception
  PRIVATE Ceres::ceres Boost::graph opencv_imgproc yaml-cpp
  FIND OpenCV)
fvp_add_module(planning
  PUBLIC fvp::map fvp::robot fvp::perception
  PRIVATE yaml-cpp Threads::Threads
  FIND octomap OpenCV)
# Where findDataFile looks for configs/ and robots/: the source tree, then the
# installed share/fvp (both also overridable at run time by $FVP_DATA_DIR).
if(TARGET fvp_planning)
  get_target_property(_fvp_planning_type fvp_planning TYPE)
  if(NOT _fvp_planning_type STREQUAL "INTERFACE_LIBRARY")
    target_compile_definitions(fvp_planning PRIVATE
      FVP_PLANNING_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
      FVP_PLANNING_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/fvp")
  endif()
endif()
# The simulator: scenes, rendering, and the simulated closed loop (its
# camera implements fvp::planning's Camera).
fvp_add_module(sim
  PUBLIC fvp::io fvp::planning
  PRIVATE embree apriltag::apriltag yaml-cpp opencv_imgproc Threads::Threads
  FIND octomap OpenCV)
# The Table I experiment harness (fvp-experiment).
fvp_add_module(experiment
  PUBLIC fvp::sim fvp::sizing
  PRIVATE Threads::Threads
  FIND octomap OpenCV)
# The umbrella: everything.
fvp_add_module(fvp PUBLIC fvp::experiment)
