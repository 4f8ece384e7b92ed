# An outside project embedding dipte through its installed CMake package.
cmake_minimum_required(VERSION 3.20)
project(dipte_consumer LANGUAGES CXX)
find_package(dipte 0.1 CONFIG REQUIRED)
add_executable(dipte_consumer main.cpp)
target_link_libraries(dipte_consumer PRIVATE dipte::core)
