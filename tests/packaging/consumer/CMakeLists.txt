# A user's own project: finds the installed package and links both libraries.
cmake_minimum_required(VERSION 3.25)
project(consumer LANGUAGES CXX)
find_package(displayfile REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE df::interpreter df::displayfile)
