# libFuzzer targets (clang: -fsanitize=fuzzer), one per parser of outside input. Run by
# scripts/test_sanitizers.sh for a bounded time on the corpus beside them.
foreach(target fuzz_profile fuzz_profile_columns fuzz_config fuzz_mesh fuzz_mesh_vehicle fuzz_vehicle)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dipte::core)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
