find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(dipte_tests
  test_orbit.cpp
  test_atmosphere.cpp
  test_elliptic.cpp
  test_basis_fit.cpp
  test_coefficient_source.cpp
  test_pitch.cpp
  test_nonlinear_pitch.cpp
  test_nonlinear_chaos.cpp
  test_attitude.cpp
  test_floquet.cpp
  test_rotation.cpp
  test_periodic_motion.cpp
  test_continuation.cpp
  test_sweep.cpp
  test_points.cpp
  test_uncertain.cpp
  test_gravity_gradient.cpp
  test_magnus_kernel.cpp
  test_breakpoints.cpp
  test_aero_mesh.cpp
  test_aero_checks.cpp
  test_aero_panels.cpp
  test_aero_lateral.cpp
  test_interrupt.cpp
  test_aero_coupling.cpp
  test_bad_input_corpus.cpp
  test_chart_io.cpp
  test_mission.cpp
  test_roll_yaw.cpp
  test_roll_yaw_margin.cpp
  test_choice.cpp
  test_describe.cpp)
target_link_libraries(dipte_tests PRIVATE dipte::core GTest::gtest_main)
# The kernel test reaches the engine's private detail/ headers.
target_include_directories(dipte_tests PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
# Golden values and fixtures shared with pytest live in tests/golden.
target_compile_definitions(dipte_tests PRIVATE
  DIPTE_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  DIPTE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  DIPTE_BAD_INPUTS_DIR="${PROJECT_SOURCE_DIR}/tests/bad_inputs")
gtest_discover_tests(dipte_tests DISCOVERY_TIMEOUT 60)

# The installed CMake package: install this build into a scratch prefix, then configure,
# build and run an outside project that uses find_package(dipte CONFIG).
set(consumer_prefix "${PROJECT_BINARY_DIR}/consumer-prefix")
set(consumer_build "${PROJECT_BINARY_DIR}/consumer-build")
add_test(NAME consumer.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${consumer_prefix})
add_test(NAME consumer.configure
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${consumer_build}
                 -G ${CMAKE_GENERATOR} -DCMAKE_PREFIX_PATH=${consumer_prefix}
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
add_test(NAME consumer.build COMMAND ${CMAKE_COMMAND} --build ${consumer_build})
add_test(NAME consumer.run COMMAND ${consumer_build}/dipte_consumer)
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP consumer_installed)
set_tests_properties(consumer.configure PROPERTIES FIXTURES_REQUIRED consumer_installed
                                                   FIXTURES_SETUP consumer_configured)
set_tests_properties(consumer.build PROPERTIES FIXTURES_REQUIRED consumer_configured
                                               FIXTURES_SETUP consumer_built)
set_tests_properties(consumer.run PROPERTIES FIXTURES_REQUIRED consumer_built
                     PASS_REGULAR_EXPRESSION "period 5615\\.19 s.*with gravity gradient: phi -69\\.2176[0-9]* \\(period_doubling\\).*phi -1\\.04348, C_ma boundary below -1\\.63788")

# The source tree embedded with add_subdirectory: configure, build and run an outside project
# (consumer_subdir/) that adds this checkout as its subdirectory. It compiles dipte_core
# again, with this build's compiler, build type, sanitizer option and compiler launcher: with
# ccache (scripts/common.sh) the objects come from this build's cache entries. Only the
# consumer's target is built (dipte's own tests and apps are off there anyway).
# The build type's flags and the fuzz option are passed on too (scripts/test_sanitizers.sh sets
# both), so that the core's objects are the same and come from the cache.
set(subdir_consumer_build "${PROJECT_BINARY_DIR}/consumer-subdir-build")
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
add_test(NAME consumer_subdir.configure
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer_subdir -B ${subdir_consumer_build}
                 -G ${CMAKE_GENERATOR} -DDIPTE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DCMAKE_CXX_FLAGS_${build_type_upper}=${CMAKE_CXX_FLAGS_${build_type_upper}}"
                 -DDIPTE_SANITIZE=${DIPTE_SANITIZE} -DDIPTE_FUZZ=${DIPTE_FUZZ})
add_test(NAME consumer_subdir.build
         COMMAND ${CMAKE_COMMAND} --build ${subdir_consumer_build} --target dipte_consumer)
add_test(NAME consumer_subdir.run COMMAND ${subdir_consumer_build}/dipte_consumer)
set_tests_properties(consumer_subdir.configure PROPERTIES FIXTURES_SETUP consumer_subdir_configured)
set_tests_properties(consumer_subdir.build PROPERTIES FIXTURES_REQUIRED consumer_subdir_configured
                                                      FIXTURES_SETUP consumer_subdir_built)
set_tests_properties(consumer_subdir.run PROPERTIES FIXTURES_REQUIRED consumer_subdir_built
                     PASS_REGULAR_EXPRESSION "period 5615\\.19 s.*with gravity gradient: phi -69\\.2176[0-9]* \\(period_doubling\\).*phi -1\\.04348, C_ma boundary below -1\\.63788")
