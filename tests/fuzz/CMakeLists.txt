# libFuzzer targets (clang only): configure with the "fuzz" preset.
foreach(target fuzz_config fuzz_grain_file fuzz_checkpoint fuzz_lammps_dump)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dustsim_library)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
