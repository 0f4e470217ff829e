# A user's own animation program: finds the installed package with its viewer component.
cmake_minimum_required(VERSION 3.25)
project(viewer_consumer LANGUAGES CXX)
find_package(displayfile REQUIRED COMPONENTS viewer)
add_executable(viewer_consumer main.cpp)
target_link_libraries(viewer_consumer PRIVATE df::viewer)
