cmake_minimum_required(VERSION 3.25)
project(cavoid VERSION 0.1.0
  DESCRIPTION "Spacecraft collision-avoidance manoeuvre planning (impulsive CW box exit, electrostatic)"
  LANGUAGES CXX)

option(CAVOID_BUILD_TESTS "Build the ctest suite" ${PROJECT_IS_TOP_LEVEL})
option(CAVOID_BUILD_APPS "Build the command-line tools" ${PROJECT_IS_TOP_LEVEL})
option(CAVOID_BUILD_BENCHMARKS "Build the benchmark programs (not run by ctest)" ${PROJECT_IS_TOP_LEVEL})
option(CAVOID_WARNINGS_AS_ERRORS "Treat compiler warnings as errors on cavoid's own targets" OFF)
option(CAVOID_SANITIZE "Build cavoid's own targets with address+undefined sanitizers" OFF)
option(CAVOID_INSTALL "Generate cavoid's install rules and CMake package" ${PROJECT_IS_TOP_LEVEL})
option(CAVOID_BUILD_PYTHON "Build the Python extension module cavoid._cavoid (python/)" OFF)

# A default build type only when cavoid is the top-level project: a parent project's
# choice (or its lack of one) is its own business.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/CavoidTargetOptions.cmake)

find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(NLopt 2.7 CONFIG REQUIRED)
find_package(SUNDIALS 6 CONFIG REQUIRED COMPONENTS cvode nvecserial sunnonlinsolfixedpoint)
find_package(pugixml CONFIG REQUIRED)
if(TARGET NLopt::nlopt)
  set(CAVOID_NLOPT_TARGET NLopt::nlopt)
else()
  set(CAVOID_NLOPT_TARGET NLopt::nlopt_cxx)
endif()

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/cavoid/version.hpp @ONLY)

add_library(cavoid
  src/astro/gravity.cpp
  src/astro/kepler_stm.cpp
  src/avoidance/avoidance_boundary.cpp
  src/avoidance/avoidance_problem.cpp
  src/avoidance/burn_verification.cpp
  src/avoidance/dynamics.cpp
  src/avoidance/exact_avoidance.cpp
  src/avoidance/manoeuvred_ephemeris.cpp
  src/avoidance/multi_conjunction_avoidance.cpp
  src/avoidance/multi_pc_manoeuvre.cpp
  src/avoidance/nlopt_cross_check.cpp
  src/avoidance/nlopt_planner.cpp
  src/avoidance/pc_manoeuvre.cpp
  src/avoidance/pc_method_manoeuvre.cpp
  src/avoidance/pc_method_steps.cpp
  src/avoidance/pc_method_axis_burn.cpp
  src/avoidance/pc_method_execution_error.cpp
  src/avoidance/pc_method_constraints.cpp
  src/avoidance/pc_method_several.cpp
  src/avoidance/pc_method_several_constraints.cpp
  src/avoidance/model_return.cpp
  src/avoidance/pc_restitution.cpp
  src/avoidance/restitution.cpp
  src/avoidance/several_conjunctions.cpp
  src/avoidance/sweep.cpp
  src/avoidance/trade_space.cpp
  src/avoidance/operational_constraints.cpp
  src/avoidance/fixed_axis_burn.cpp
  src/avoidance/aggregate_pc.cpp
  src/conjunction/cdm_conjunction.cpp
  src/conjunction/cdm_keywords.cpp
  src/conjunction/cdm_reader.cpp
  src/conjunction/cdm_values.cpp
  src/conjunction/cdm_writer.cpp
  src/conjunction/collision_rate.cpp
  src/conjunction/encounter_duration.cpp
  src/conjunction/encounter_geometry.cpp
  src/conjunction/hard_body_radius.cpp
  src/conjunction/nc3d.cpp
  src/conjunction/nc3d_passages.cpp
  src/conjunction/nc2d.cpp
  src/conjunction/pc_2d.cpp
  src/conjunction/pc_dilution.cpp
  src/conjunction/pc_method.cpp
  src/conjunction/pc_monte_carlo.cpp
  src/conjunction/pc_usage.cpp
  src/conjunction/utc_time.cpp
  src/conjunction/cdm_inputs.cpp
  src/conjunction/cdm_screen.cpp
  src/electrostatic/charge_cost.cpp
  src/electrostatic/charge_schedule.cpp
  src/electrostatic/charge_sweeps.cpp
  src/electrostatic/charged_simulation.cpp
  src/electrostatic/debye_compensation.cpp
  src/electrostatic/debye_sweep.cpp
  src/electrostatic/encounter_flight.cpp
  src/electrostatic/robust_schedule.cpp
  src/electrostatic/shielded_flight.cpp
  src/impulsive/gavigan_cases.cpp
  src/impulsive/thrusters.cpp
  src/io/charge_csv.cpp
  src/io/csv_writer.cpp
  src/io/oem.cpp
  src/io/pc_methods_csv.cpp
  src/io/plan_csv.cpp
  src/io/restitution_csv.cpp
  src/io/sweep_csv.cpp
  src/io/trade_space_csv.cpp
  src/io/pc_csv.cpp
  src/io/pc_screen_csv.cpp
  src/numerics/binomial_interval.cpp
  src/numerics/cvode_integrator.cpp
  src/relative/j2_transition_model.cpp
  src/relative/kepler_transition_model.cpp
  src/astro/deviation_propagation.cpp
  src/avoidance/several_verification.cpp
  src/avoidance/execution_error.cpp
  src/avoidance/direction_search.cpp
  src/avoidance/execution_error_planner.cpp
  src/avoidance/several_execution_error.cpp
  src/avoidance/fixed_axis_execution_error.cpp
  src/avoidance/execution_error_verification.cpp
  src/io/execution_error_csv.cpp)
add_library(cavoid::cavoid ALIAS cavoid)
target_compile_features(cavoid PUBLIC cxx_std_17)
target_include_directories(cavoid PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cavoid
  PUBLIC Eigen3::Eigen
  PRIVATE ${CAVOID_NLOPT_TARGET} SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunnonlinsolfixedpoint
          pugixml::pugixml)
set_target_properties(cavoid PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  POSITION_INDEPENDENT_CODE ON EXPORT_NAME cavoid)
cavoid_target_options(cavoid)

# The CDMs the tests, benchmarks and docs use live in the repository (data/cdm/README.md
# gives each file's source and licence).
set(CAVOID_CDM_DATA_DIR "${PROJECT_SOURCE_DIR}/data/cdm")

# The CLIs' private support library: complete-or-nothing output files and the signal handling
# that removes their temporaries (apps/cli_support). Not part of the library, not installed.
if(CAVOID_BUILD_APPS OR CAVOID_BUILD_TESTS)
  add_library(cavoid_cli STATIC apps/cli_support/output_file.cpp apps/cli_support/output_guard.cpp)
  target_include_directories(cavoid_cli PUBLIC ${PROJECT_SOURCE_DIR}/apps/cli_support)
  target_link_libraries(cavoid_cli PUBLIC cavoid::cavoid)
  cavoid_target_options(cavoid_cli)
endif()

if(CAVOID_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(CAVOID_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CAVOID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CAVOID_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# ---- build-tree package: find_package(cavoid) against this build directory ----------
set(CAVOID_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cavoid)
configure_package_config_file(cmake/cavoidConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cavoidConfig.cmake INSTALL_DESTINATION ${CAVOID_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cavoidConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
export(TARGETS cavoid NAMESPACE cavoid:: FILE ${PROJECT_BINARY_DIR}/cavoidTargets.cmake)

# ---- install / package -------------------------------------------------------
if(NOT CAVOID_INSTALL)
  return()
endif()
install(TARGETS cavoid EXPORT cavoidTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/cavoid DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/include/cavoid/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cavoid)
install(EXPORT cavoidTargets NAMESPACE cavoid:: DESTINATION ${CAVOID_CMAKE_DIR})
install(FILES ${PROJECT_BINARY_DIR}/cavoidConfig.cmake ${PROJECT_BINARY_DIR}/cavoidConfigVersion.cmake
  DESTINATION ${CAVOID_CMAKE_DIR})
