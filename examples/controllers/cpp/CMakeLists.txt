# builds the example plug-in against an installed amosclimb, with find_package only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build build
cmake_minimum_required(VERSION 3.22)
project(rear_up_wave LANGUAGES CXX)
find_package(amosclimb 0.1 CONFIG REQUIRED)
add_library(rear_up_wave MODULE rear_up_wave.cpp)
target_link_libraries(rear_up_wave PRIVATE amosclimb::sdk)
