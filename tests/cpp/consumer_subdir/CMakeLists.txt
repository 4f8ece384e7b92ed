# An outside project embedding dipte's source tree through add_subdirectory, the way the
# options in dipte's CMakeLists.txt are written for (its tests and apps stay off when it is
# not the top-level project): the same program as tests/cpp/consumer/, which uses the
# installed package instead. DIPTE_SOURCE_DIR is the dipte checkout.
cmake_minimum_required(VERSION 3.20)
project(dipte_subdir_consumer LANGUAGES CXX)
add_subdirectory("${DIPTE_SOURCE_DIR}" dipte)
add_executable(dipte_consumer "${CMAKE_CURRENT_SOURCE_DIR}/../consumer/main.cpp")
target_link_libraries(dipte_consumer PRIVATE dipte::core)
