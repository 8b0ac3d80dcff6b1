# dustsim-lammps: the reference law as a LAMMPS pair style, in a driver that
# links the system's liblammps (docs/lammps.md). Built when LAMMPS's CMake
# package (Debian: liblammps-dev) is found; the top-level CMakeLists.txt says
# so when it is not.
add_library(dustsim_lammps_law STATIC law_setup.cpp)
target_link_libraries(dustsim_lammps_law PUBLIC dustsim_library PRIVATE dustsim_warnings)
target_include_directories(dustsim_lammps_law PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(dustsim-lammps dustsim_lammps.cpp pair_dustsim_ringl2012.cpp)
# The compatibility header comes first (lammps/fmt_compat/fmt/format.h); the
# LAMMPS headers are SYSTEM, as they warn under the project's warnings.
target_include_directories(dustsim-lammps BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fmt_compat)
get_target_property(DUSTSIM_LAMMPS_INCLUDES LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(dustsim-lammps SYSTEM PRIVATE ${DUSTSIM_LAMMPS_INCLUDES})
# LAMMPS names the file of each error (FLERR): relative to the project, not the build machine.
target_compile_options(dustsim-lammps PRIVATE -fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
target_link_libraries(dustsim-lammps PRIVATE dustsim_lammps_law LAMMPS::lammps dustsim_warnings)
install(TARGETS dustsim-lammps RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
