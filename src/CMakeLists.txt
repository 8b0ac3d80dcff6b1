add_library(dustsim_core STATIC
  core/material.cpp
  core/validate.cpp
  contact/contact_model.cpp
  engine/particles.cpp
  engine/simulation.cpp
  neighbor/cell_table.cpp
  neighbor/verlet_list.cpp
  experiments/two_grain.cpp
  io/strict_table.cpp
  io/config.cpp
  io/json_report.cpp
)
target_include_directories(dustsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(dustsim_core
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX
  PRIVATE dustsim_warnings)
