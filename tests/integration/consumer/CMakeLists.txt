# A project outside fvp that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.22)
project(fvp_consumer LANGUAGES CXX)
find_package(fvp REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fvp::io)

# Only what sizing needs: no Embree, OMPL or OctoMap targets are loaded.
find_package(fvp REQUIRED COMPONENTS sizing)
add_executable(size_folder size_folder.cpp)
target_link_libraries(size_folder PRIVATE fvp::sizing)

# A robot program: planning without the simulator.
find_package(fvp REQUIRED COMPONENTS planning)
add_executable(plan_step plan_step.cpp)
target_link_libraries(plan_step PRIVATE fvp::planning)
