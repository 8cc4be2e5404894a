# The library's sources, in two lists so that the fuzz build (fuzz/CMakeLists.txt) compiles
# exactly the reader and simulator the library has, without a second list that can fall behind.
#   boomerang_simulation_sources: problem files, physics, integrators, simulation, its CSV (no
#                                 Ceres, no NLopt): what the fuzz targets need.
#   boomerang_search_sources:     dispersion and the optimizer.
#   boomerang_public_headers:     the front door, the only headers installed: what a library
#                                 user includes, closed under their own includes (the install
#                                 test builds an outside project against exactly these, and
#                                 PublicHeaders.* compiles each on its own).
# Paths are relative to this directory.
set(boomerang_simulation_sources
  airfoil_polar.cc
  averaged_load_table.cc
  blade_element_aerodynamics.cc
  boomerang_dynamics.cc
  builtin_polars.cc
  clock.cc
  energy_check.cc
  family_options.cc
  flight_result.cc
  gauss_legendre.cc
  optimizer_options.cc
  planform.cc
  problem.cc
  problem_file.cc
  problem_messages.cc
  problem_rules.cc
  problem_schema.cc
  search_box_rules.cc
  section_polars.cc
  simulation.cc
  spelling_suggestion.cc
  throw_state.cc
  tip_loss.cc
  toml_walker.cc
  trajectory_csv.cc
  two_wing_geometry.cc
)
set(boomerang_search_sources
  curve_continuation.cc
  dispersion.cc
  dispersion_csv.cc
  dispersion_sampler.cc
  dispersion_spec.cc
  family_choice.cc
  family_csv.cc
  family_stage.cc
  family_summary.cc
  global_search.cc
  local_polish.cc
  optimization_summary.cc
  optimizer.cc
  return_conditions.cc
  return_family.cc
  robust_stage.cc
  throw_objective.cc
)
set(boomerang_public_headers
  attitude.h
  clock.h
  dispersion.h
  dispersion_csv.h
  dispersion_sampler.h
  dispersion_spec.h
  integrator_tolerance.h
  enum_names.h
  family_csv.h
  family_options.h
  family_summary.h
  flight_result.h
  flight_run_options.h
  optimization_summary.h
  optimizer.h
  optimizer_options.h
  problem.h
  problem_file.h
  return_family.h
  scalar.h
  simulation.h
  state.h
  stop_condition.h
  throw_state.h
  trajectory_csv.h
  units.h
)
