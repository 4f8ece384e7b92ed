add_executable(dipte_sweep dipte_sweep.cpp)
target_link_libraries(dipte_sweep PRIVATE dipte::core)
install(TARGETS dipte_sweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
