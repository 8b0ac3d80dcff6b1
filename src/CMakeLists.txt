# The library in layers, each a target that links only the layers it uses
# (docs/architecture.md), all below it in the order core < render < contact
# < state < neighbor < engine < analysis < io < generate < experiments <
# sweep. A layer compiles against an include root that holds only its own
# folder and those of the layers it uses (directly or through them), so an
# include of any other layer does not build (the headers are not there).

set(DUSTSIM_LAYERS core render contact state neighbor engine analysis io generate experiments sweep)

set(core_SOURCES core/material.cpp core/validate.cpp core/interrupt.cpp core/collision_spec.cpp)
set(render_SOURCES render/image.cpp render/sphere_renderer.cpp)
set(contact_SOURCES contact/contact_model.cpp contact/derived_constants.cpp contact/jkr_dt_model.cpp
  contact/contact_laws.cpp)
set(state_SOURCES state/particles.cpp)
set(neighbor_SOURCES neighbor/cell_table.cpp neighbor/verlet_list.cpp)
set(engine_SOURCES
  engine/simulation.cpp engine/velocity_verlet.cpp engine/drift_bound.cpp engine/contact_kernel.cpp
  engine/force_schedule.cpp engine/part_forces.cpp engine/thread_schedule.cpp engine/spatial_order.cpp
  engine/guards.cpp)
set(analysis_SOURCES
  analysis/filling_factor.cpp analysis/fragments.cpp analysis/radial_profile.cpp analysis/settle.cpp
  analysis/outcome.cpp analysis/aggregate_shape.cpp)
set(io_SOURCES
  io/strict_table.cpp io/config.cpp io/config_keys.cpp io/json_report.cpp io/atomic_file.cpp io/grain_file.cpp io/lammps_dump.cpp
  io/checkpoint.cpp io/snapshot_writers.cpp io/pictures.cpp io/lammps_input.cpp)
set(generate_SOURCES
  generate/cluster_growth.cpp generate/grown_particles.cpp generate/collision_setup.cpp generate/ballistic.cpp generate/particle_cluster.cpp
  generate/cluster_cluster.cpp generate/compaction.cpp generate/aggregate.cpp generate/grain_radii.cpp)
set(experiments_SOURCES
  experiments/two_grain.cpp experiments/two_grain_json.cpp experiments/collision_run.cpp
  experiments/collision_job.cpp experiments/settle_tracker.cpp experiments/run_files.cpp
  experiments/job_observer.cpp experiments/csv_log.cpp experiments/material_report.cpp
  experiments/cluster_report.cpp experiments/history_json.cpp experiments/run_folder.cpp
  experiments/run_identity.cpp)
set(sweep_SOURCES sweep/study.cpp sweep/sweep_runner.cpp sweep/report.cpp sweep/study_results.cpp
  sweep/fragment_statistics.cpp sweep/outcome_table.cpp sweep/outcome_table_writer.cpp)

# The layers that hold what the fuzz targets read (configuration, grain files,
# checkpoints) and so carry libFuzzer's coverage instrumentation when
# DUSTSIM_FUZZ is on (tests/fuzz).
set(DUSTSIM_FUZZED_LAYERS core io)

# What each layer needs from outside the project.
set(core_LIBS fmt::fmt OpenMP::OpenMP_CXX Threads::Threads)  # OpenMP: the simd loops of every layer
set(render_LIBS PNG::PNG)
set(io_LIBS nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus ZLIB::ZLIB)

# The layers each layer uses directly (its includes); a layer sees and links
# these and, through them, theirs: a DAG, not a chain (libpng, render's,
# reaches only io and the layers above it).
set(core_DEPS "")
set(render_DEPS core)
set(contact_DEPS core)
set(state_DEPS core)
set(neighbor_DEPS state)
set(engine_DEPS contact neighbor)
set(analysis_DEPS neighbor)
set(io_DEPS analysis contact engine render)
set(generate_DEPS io)
set(experiments_DEPS generate)
set(sweep_DEPS experiments)

foreach(layer IN LISTS DUSTSIM_LAYERS)
  # The layers below it that it may use: its DEPS and theirs (each defined above it).
  set(${layer}_CLOSURE ${${layer}_DEPS})
  foreach(dep IN LISTS ${layer}_DEPS)
    if(NOT ${dep}_DEFINED)
      message(FATAL_ERROR "layer ${layer} uses ${dep}, which is not below it in DUSTSIM_LAYERS")
    endif()
    list(APPEND ${layer}_CLOSURE ${${dep}_CLOSURE})
  endforeach()
  list(REMOVE_DUPLICATES ${layer}_CLOSURE)
  set(${layer}_DEFINED TRUE)
  # The include root of this layer: links to its folder and those it may use, nothing else.
  set(root ${CMAKE_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${root})
  file(GLOB present RELATIVE ${root} ${root}/*)
  foreach(name IN LISTS present)
    if(NOT name IN_LIST ${layer}_CLOSURE AND NOT name STREQUAL layer)
      file(REMOVE ${root}/${name})
    endif()
  endforeach()
  foreach(visible IN LISTS ${layer}_CLOSURE ITEMS ${layer})
    if(NOT EXISTS ${root}/${visible})
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${visible} ${root}/${visible} SYMBOLIC)
    endif()
  endforeach()
  add_library(dustsim_${layer} STATIC ${${layer}_SOURCES})
  target_include_directories(dustsim_${layer} PRIVATE ${root} ${CMAKE_BINARY_DIR}/generated)
  target_compile_options(dustsim_${layer} PRIVATE -fno-math-errno -fno-trapping-math)
  if(DUSTSIM_FUZZ AND layer IN_LIST DUSTSIM_FUZZED_LAYERS)
    target_compile_options(dustsim_${layer} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  target_link_libraries(dustsim_${layer} PUBLIC ${${layer}_LIBS} PRIVATE dustsim_warnings)
  foreach(dep IN LISTS ${layer}_DEPS)
    target_link_libraries(dustsim_${layer} PUBLIC dustsim_${dep})
  endforeach()
endforeach()
add_dependencies(dustsim_io dustsim_version)

# Everything, for the programs above the library (app, tests, benchmarks, the
# Python module): every layer's headers and the top layer, which links the rest.
add_library(dustsim_library INTERFACE)
target_include_directories(dustsim_library INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(dustsim_library INTERFACE dustsim_sweep)
