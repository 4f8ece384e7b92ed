# No link-time optimisation (pybind11_add_module adds it to Release builds unless this is
# defined): the engine (libdipte_core.a) is compiled without it, so it would optimise only the
# binding code, while its link redoes all of that code's generation on every build (about a
# minute of one core; the compiler cache cannot keep it) in the editable install and the wheel.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_core MODULE
  module.cpp
  register_errors.cpp
  register_orbit.cpp
  register_atmosphere.cpp
  register_fit.cpp
  register_model.cpp
  register_parameters.cpp
  register_floquet.cpp
  register_sweep.cpp
  register_uncertain.cpp
  register_config.cpp
  register_aero.cpp
  register_nonlinear.cpp
  register_attitude.cpp
  register_mission.cpp
  register_roll_yaw.cpp
  register_pickle.cpp
  register_reprs.cpp
  text_signatures.cpp)
target_link_libraries(_core PRIVATE dipte::core)
target_compile_definitions(_core PRIVATE DIPTE_VERSION="${PROJECT_VERSION}")
# The binding code optimised for size (-Os after the build type's -O3, so it wins): it converts
# arguments and results around calls into the engine (libdipte_core.a keeps -O3, and every loop
# over cells or steps is there), and its template-heavy translation units compile in about 35 %
# less time than at -O3 (register_pickle.cpp: 50.6 -> 32.6 s of one core, measured).
target_compile_options(_core PRIVATE $<$<NOT:$<CONFIG:Debug>>:-Os>)
install(TARGETS _core LIBRARY DESTINATION dipte)
