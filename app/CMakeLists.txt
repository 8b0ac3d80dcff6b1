add_executable(dustsim
  main.cpp
  common.cpp
  cmd_material.cpp
  cmd_pair.cpp
  cmd_vfrag.cpp
  cmd_grow.cpp
  cmd_collide.cpp
  cmd_analyze.cpp
  cmd_run.cpp
  cmd_sweep.cpp
  cmd_table.cpp
  cmd_keys.cpp
  cmd_export_lammps.cpp
  progress.cpp
)
# Large allocations on huge pages (speed only). Sanitizer runtimes bring their
# own operator new, which this would clash with.
if(NOT DUSTSIM_SANITIZE)
  target_sources(dustsim PRIVATE huge_pages.cpp)
endif()
target_link_libraries(dustsim PRIVATE dustsim_library CLI11::CLI11 dustsim_warnings)
# The figure scripts are found in the source tree the binary was built from.
target_compile_definitions(dustsim PRIVATE DUSTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS dustsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
