add_executable(dipte_sweep dipte_sweep.cpp)
target_link_libraries(dipte_sweep PRIVATE dipte::core CLI11::CLI11)
target_compile_definitions(dipte_sweep PRIVATE DIPTE_VERSION="${PROJECT_VERSION}")
if(SKBUILD)
  # pip installs it beside the `dipte` console script (the environment's bin/).
  install(TARGETS dipte_sweep RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
else()
  install(TARGETS dipte_sweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
