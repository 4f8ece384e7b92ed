cmake_minimum_required(VERSION 3.20)
project(dipte VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Pitch stability of satellites in low eccentric orbits")

# Options default to ON only when dipte is the top-level project, so that a parent
# project embedding dipte through add_subdirectory does not build our tests.
option(DIPTE_BUILD_TESTS  "Build the GoogleTest suite and the consumer test" ${PROJECT_IS_TOP_LEVEL})
option(DIPTE_BUILD_APPS   "Build the dipte_sweep executable" ${PROJECT_IS_TOP_LEVEL})
option(DIPTE_BUILD_PYTHON "Build the pybind11 extension dipte._core" OFF)
option(DIPTE_NATIVE       "Compile for this machine's CPU (-march=native)" OFF)
option(DIPTE_SANITIZE     "AddressSanitizer and UndefinedBehaviorSanitizer (tests and consumers inherit them)" OFF)
option(DIPTE_FUZZ         "libFuzzer targets of the parsers (clang; implies the sanitizers)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Dependencies, found once.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED CONFIG COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(DIPTE_BUILD_APPS)
  find_package(CLI11 2 REQUIRED CONFIG)  # dipte_sweep's argument parser (header-only)
endif()

# The embedded density profiles: data/*.txt compiled into the library so that the C++
# executable and embedding programs need no data files at run time.
set(DIPTE_PROFILE_FILES
    "${PROJECT_SOURCE_DIR}/data/density_nrlmsise00_f107_150.txt"
    "${PROJECT_SOURCE_DIR}/data/density_nrlmsise00_f107_070.txt"
    "${PROJECT_SOURCE_DIR}/data/density_nrlmsise00_f107_250.txt")
set(DIPTE_PROFILE_NAMES mean low high)
set(DIPTE_EMBEDDED_ENTRIES "")
foreach(name file IN ZIP_LISTS DIPTE_PROFILE_NAMES DIPTE_PROFILE_FILES)
  file(READ "${file}" contents)
  get_filename_component(base "${file}" NAME)
  string(APPEND DIPTE_EMBEDDED_ENTRIES
         "    {\"${name}\", \"${base}\", R\"dipte_profile(${contents})dipte_profile\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
endforeach()
configure_file(cpp/src/embedded_profiles.cpp.in
               "${PROJECT_BINARY_DIR}/generated/embedded_profiles.cpp" @ONLY)

add_library(dipte_core STATIC
  cpp/src/errors.cpp
  cpp/src/choice.cpp
  cpp/src/interrupt.cpp
  cpp/src/text_file.cpp
  cpp/src/orbit.cpp
  cpp/src/atmosphere.cpp
  cpp/src/elliptic.cpp
  cpp/src/fit_target.cpp
  cpp/src/basis_fit.cpp
  cpp/src/periodic_spline.cpp
  cpp/src/coefficient_source.cpp
  cpp/src/forcing.cpp
  cpp/src/periodic_system.cpp
  cpp/src/model.cpp
  cpp/src/model_spec.cpp
  cpp/src/parameters.cpp
  cpp/src/family.cpp
  cpp/src/solar.cpp
  cpp/src/uncertain.cpp
  cpp/src/fast_grid.cpp
  cpp/src/cvode.cpp
  cpp/src/pitch.cpp
  cpp/src/nonlinear_pitch.cpp
  cpp/src/attitude.cpp
  cpp/src/magnus.cpp
  cpp/src/kernels/magnus_baseline.cpp
  cpp/src/floquet.cpp
  cpp/src/margin.cpp
  cpp/src/rotation.cpp
  cpp/src/periodic_motion.cpp
  cpp/src/roll_yaw.cpp
  cpp/src/roll_yaw_fast.cpp
  cpp/src/sweep.cpp
  cpp/src/lyapunov.cpp
  cpp/src/config.cpp
  cpp/src/mission.cpp
  cpp/src/describe.cpp
  cpp/src/chart_io.cpp
  cpp/src/aero/mesh.cpp
  cpp/src/aero/shapes.cpp
  cpp/src/aero/mass.cpp
  cpp/src/aero/gas_surface.cpp
  cpp/src/aero/shadowing.cpp
  cpp/src/aero/panel_aero.cpp
  cpp/src/aero/vehicle_file.cpp
  cpp/src/aero/coupling.cpp
  "${PROJECT_BINARY_DIR}/generated/embedded_profiles.cpp")
add_library(dipte::core ALIAS dipte_core)
set_target_properties(dipte_core PROPERTIES
  OUTPUT_NAME dipte_core
  EXPORT_NAME core
  POSITION_INDEPENDENT_CODE ON
  CXX_EXTENSIONS OFF)
target_compile_features(dipte_core PUBLIC cxx_std_17)
target_include_directories(dipte_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(dipte_core PRIVATE cpp/src)
# Parallelism is the outer grid loop; Eigen must not start threads of its own.
target_compile_definitions(dipte_core PUBLIC EIGEN_DONT_PARALLELIZE)
target_link_libraries(dipte_core
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense OpenMP::OpenMP_CXX)
target_compile_options(dipte_core PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
if(DIPTE_NATIVE)
  target_compile_options(dipte_core PRIVATE -march=native)
endif()
# Sanitizers are PUBLIC: whatever links dipte::core (tests, dipte_sweep, an installed
# consumer) is compiled and linked with them too, so their runtime is always present.
if(DIPTE_SANITIZE OR DIPTE_FUZZ)
  target_compile_options(dipte_core PUBLIC
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(dipte_core PUBLIC -fsanitize=address,undefined)
  # clang's UBSan checks float conversions, which Debian's toml++ formatter trips (not dipte's
  # code): that one check stays recoverable so that tests/ubsan.supp can name the toml++ file;
  # anywhere else it still stops the program (UBSAN_OPTIONS=halt_on_error=1).
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(dipte_core PUBLIC -fsanitize-recover=float-cast-overflow)
    # Eigen's own code without UBSan's checks (ASan keeps them): see the file for why.
    target_compile_options(dipte_core PUBLIC
      "-fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/ubsan_ignore.txt")
  endif()
  # libFuzzer's coverage instrumentation, PRIVATE: the core is compiled once for both the
  # sanitizer tests and the fuzz targets (one build folder). A program linked without
  # -fsanitize=fuzzer (the GoogleTest suite, dipte_sweep, the consumers) gets the
  # sanitizer runtime's empty coverage callbacks; the fuzz targets link libFuzzer
  # (tests/fuzz/CMakeLists.txt).
  if(DIPTE_FUZZ)
    target_compile_options(dipte_core PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endif()

# The fast path's kernel, once per instruction set, picked at run time by the CPU
# (cpp/src/detail/magnus.hpp). No FMA contraction: every variant must give the same bits.
set_source_files_properties(cpp/src/kernels/magnus_baseline.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(dipte_core PRIVATE cpp/src/kernels/magnus_avx2.cpp cpp/src/kernels/magnus_avx512.cpp)
  set_source_files_properties(cpp/src/kernels/magnus_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  set_source_files_properties(cpp/src/kernels/magnus_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-ffp-contract=off")
  set_source_files_properties(cpp/src/magnus.cpp PROPERTIES COMPILE_DEFINITIONS DIPTE_HAVE_X86_KERNELS)
endif()

if(DIPTE_BUILD_APPS)
  add_subdirectory(cpp/apps)
endif()

if(DIPTE_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 3 CONFIG REQUIRED)
  add_subdirectory(cpp/bindings)
endif()

if(DIPTE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(DIPTE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Installed CMake package: find_package(dipte CONFIG) -> dipte::core.
if(NOT SKBUILD)
  install(TARGETS dipte_core EXPORT dipteTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY cpp/include/dipte DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT dipteTargets NAMESPACE dipte::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dipte)
  configure_package_config_file(cmake/dipteConfig.cmake.in
    "${PROJECT_BINARY_DIR}/dipteConfig.cmake"
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dipte)
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/dipteConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/dipteConfig.cmake"
                "${PROJECT_BINARY_DIR}/dipteConfigVersion.cmake"
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dipte)
endif()
