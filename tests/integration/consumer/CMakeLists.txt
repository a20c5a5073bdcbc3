# A project outside fvp that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.22)
project(fvp_consumer LANGUAGES CXX)
find_package(fvp REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fvp::io)

# Only what sizing needs: no Embree, OMPL or OctoMap targets are loaded.
find_package(fvp REQUIRED COMPONENTS sizing)
