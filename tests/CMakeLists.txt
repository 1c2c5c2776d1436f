find_package(Catch2 2 CONFIG REQUIRED)
include(Catch)

# Catch2's main in its own object library, compiled once.
add_library(cavoid_catch_main OBJECT catch_main.cpp)
target_link_libraries(cavoid_catch_main PUBLIC Catch2::Catch2)

add_executable(cavoid_tests
  astro/conic.test.cpp
  astro/equinoctial.test.cpp
  astro/universal_kepler.test.cpp
  astro/gravity.test.cpp
  astro/kepler_stm.test.cpp
  avoidance/burn_verification.test.cpp
  conjunction/cdm.test.cpp
  conjunction/collision_rate.test.cpp
  conjunction/cdm_small_gaps.test.cpp
  conjunction/cdm_xml_input.test.cpp
  conjunction/encounter_geometry.test.cpp
  avoidance/avoidance_problem.test.cpp
  avoidance/exact_avoidance.test.cpp
  avoidance/multi_conjunction_avoidance.test.cpp
  conjunction/nc3d.test.cpp
  conjunction/nc3d_passages.test.cpp
  conjunction/nc2d.test.cpp
  conjunction/pc_2d.test.cpp
  conjunction/pc_dilution.test.cpp
  conjunction/pc_method.test.cpp
  conjunction/pc_monte_carlo.test.cpp
  conjunction/pc_usage.test.cpp
  conjunction/pc_2d_property.test.cpp
  conjunction/pc_validation.test.cpp
  avoidance/tca_criterion.test.cpp
  avoidance/pc_method_manoeuvre.test.cpp
  avoidance/pc_method_constraints.test.cpp
  avoidance/pc_method_several.test.cpp
  avoidance/pc_method_several_constraints.test.cpp
  electrostatic/charge_cost.test.cpp
  electrostatic/charge_schedule.test.cpp
  electrostatic/charge_schedule_property.test.cpp
  electrostatic/charged_simulation.test.cpp
  electrostatic/coulomb.test.cpp
  electrostatic/debye_sweep.test.cpp
  electrostatic/encounter_flight.test.cpp
  electrostatic/robust_schedule.test.cpp
  electrostatic/shielded_flight.test.cpp
  impulsive/box_exit.test.cpp
  avoidance/nlopt_planner.test.cpp
  avoidance/pc_manoeuvre.test.cpp
  avoidance/model_return.test.cpp
  avoidance/pc_restitution.test.cpp
  avoidance/pc_return_after_burn.test.cpp
  avoidance/planner_concept.test.cpp
  avoidance/reliability.test.cpp
  impulsive/propellant.test.cpp
  avoidance/restitution.test.cpp
  avoidance/sweep.test.cpp
  avoidance/operational_constraints.test.cpp
  avoidance/fixed_axis_burn.test.cpp
  avoidance/fixed_axis_execution_error.test.cpp
  avoidance/several_execution_error.test.cpp
  avoidance/several_execution_error_verification.test.cpp
  avoidance/aggregate_pc.test.cpp
  avoidance/operations_combined.test.cpp
  impulsive/thrusters.test.cpp
  io/charge_csv.test.cpp
  io/csv_writer.test.cpp
  io/oem.test.cpp
  io/output_file.test.cpp
  numerics/binomial_interval.test.cpp
  numerics/cvode_integrator.test.cpp
  numerics/quadrature.test.cpp
  numerics/roots.test.cpp
  relative/cw.test.cpp
  relative/cw_validity.test.cpp
  relative/cw_rendezvous.test.cpp
  relative/j2_transition_model.test.cpp
  relative/kepler_transition_model.test.cpp
  relative/linear_transition_model.test.cpp
  astro/deviation_propagation.test.cpp
  avoidance/several_verification.test.cpp
  core/ordered_parallel.test.cpp
  conjunction/cdm_screen.test.cpp
  conjunction/pc_monte_carlo_parts.test.cpp
  avoidance/execution_error.test.cpp
  avoidance/execution_error_planner.test.cpp

  conjunction/nc3d_continuity.test.cpp)
target_include_directories(cavoid_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# NLopt directly too: tests check closed forms against an NLopt solution of the same problem.
target_link_libraries(cavoid_tests PRIVATE cavoid::cavoid cavoid_cli cavoid_catch_main Catch2::Catch2 ${CAVOID_NLOPT_TARGET})
cavoid_target_options(cavoid_tests)
# CAVOID_CDM_DATA_DIR (top-level CMakeLists.txt): the repository's data/cdm, real CDMs and
# fixtures alike; no test is skipped for want of data.
target_compile_definitions(cavoid_tests PRIVATE CAVOID_CDM_DATA_DIR="${CAVOID_CDM_DATA_DIR}")
catch_discover_tests(cavoid_tests)

# ---- Layering: the include rule of docs/architecture.md, and a fixture that breaks it ----
set(include_rules ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_include_rules.cmake)
add_test(NAME architecture.include_rules COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${include_rules})
# The checker must reject a tree with forbidden includes (else the test above cannot fail).
add_test(NAME architecture.include_rules_reject_forbidden
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/architecture/forbidden -P ${include_rules})
set_tests_properties(architecture.include_rules_reject_forbidden PROPERTIES
  PASS_REGULAR_EXPRESSION "area 'core' may not include 'impulsive'.*area 'impulsive' may not include 'avoidance'.*area 'conjunction' may not include 'relative'.*area 'conjunction' may not include 'avoidance'.*area 'impulsive' may not include 'io'")

# ---- CLI behaviour: exit codes, messages, no partial output ----------------------
if(CAVOID_BUILD_APPS)
  set(cli_check ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli.cmake)
  function(cavoid_cli_test_of exe name expect_exit expect_text)
    add_test(NAME cli.${exe}.${name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${exe}/${name}
              -DEXPECT_EXIT=${expect_exit} "-DEXPECT_TEXT=${expect_text}" "-DARGS=${ARGN}" -P ${cli_check})
  endfunction()
  function(cavoid_cli_test name expect_exit expect_text)
    cavoid_cli_test_of(cavoid-sweep ${name} ${expect_exit} "${expect_text}" ${ARGN})
  endfunction()
  function(charge_cli_test name expect_exit expect_text)
    cavoid_cli_test_of(cavoid-charge ${name} ${expect_exit} "${expect_text}" ${ARGN})
  endfunction()
  cavoid_cli_test(help 0 "CSV columns" --help)
  cavoid_cli_test(defaults_leo_closed 0 "leo: a = 7178.14 km" --regime leo --method closed --step-s 3600)
  cavoid_cli_test(unknown_flag 2 "--bogus" --bogus 1)
  cavoid_cli_test(negative_box 2 "--box-km" --box-km 1,-1,1)
  cavoid_cli_test(nan_altitude 2 "--altitude-km" --altitude-km nan)
  cavoid_cli_test(zero_altitude 2 "--altitude-km" --altitude-km 0)
  cavoid_cli_test(empty_window 2 "--to-h 20 is earlier than --from-h 1" --from-h 1 --to-h 20)
  cavoid_cli_test(unknown_thruster 2 "unknown thruster 'warp'" --thruster warp)
  cavoid_cli_test(unknown_regime 2 "--regime" --regime meo)
  cavoid_cli_test(box_wrong_count 2 "--box-km" --box-km 1,1)
  cavoid_cli_test(unwritable_output 1 "cannot open" --out /nonexistent-dir/x.csv)
  # Strict number parsing (apps/cli_validators.hpp): the message quotes the text as typed.
  cavoid_cli_test(box_empty_field 2 "'1,,1': field 2 is empty" --box-km 1,,1)
  cavoid_cli_test(box_four_fields 2 "has 4 fields" --box-km 1,2,3,4)
  cavoid_cli_test(box_hex 2 "'0x10' is not a decimal number" --box-km 0x10,1,1)
  cavoid_cli_test(box_not_positive 2 "field 3 is not > 0" --box-km 1,1,0)
  cavoid_cli_test(seed_negative 2 "'-1' is not in the range 0 to 18446744073709551615" --seed -1)
  cavoid_cli_test(starts_fraction 2 "'1.5' is not a whole number" --starts 1.5)
  cavoid_cli_test(from_h_overflow 2 "'1e999' is too large for a double" --from-h 1e999)
  cavoid_cli_test(step_trailing_junk 2 "'60s' is not a number" --step-s 60s)
  cavoid_cli_test(stdout_thruster 0 "propellant_kg" --regime geo --from-h 2 --to-h 1 --step-s 600 --thruster solid --out -)
  # A request beyond the documented row limit is refused before any work.
  cavoid_cli_test(row_limit 2 "implies 99623078 burn times x 1 regime(s) = 99623078 rows, more than the limit of 10000000"
    --step-s 0.0026 --method closed --regime leo)
  cavoid_cli_test(row_limit_counts_regimes 2 "implies 5180401 burn times x 2 regime(s) = 10360802 rows" --step-s 0.05
    --method closed)
  # Class 4: valid input, no solution (no burn time reachable within --dv-max-mps): exit 4, nothing written.
  cavoid_cli_test(no_manoeuvre_within_dv_max 4 "can leave the box with every impulse component within --dv-max-mps 1e-6"
    --dv-max-mps 1e-6 --regime geo --from-h 2 --to-h 1 --step-s 600)
  # Class 5: inputs that used to overflow inside, or leave the physical domain, are input errors.
  cavoid_cli_test(earth_radius_huge 2 "--earth-radius-km 1e100 is larger than the Sun" --earth-radius-km 1e100 --method closed)
  cavoid_cli_test(mu_huge 2 "--mu-km3ps2 1e300 is larger than the Sun's" --mu-km3ps2 1e300 --method closed)
  cavoid_cli_test(orbit_too_small 2 "gives a mean motion n = sqrt(mu/a^3) = inf"
    --earth-radius-km 1e-200 --altitude-km 1e-200 --regime leo --method closed)
  cavoid_cli_test(burn_too_late 2 "--to-h 1e-300: leo: t_before_tca_s = 3.6e-297 s is invalid: leaving the box needs dv"
    --from-h 1e-300 --to-h 1e-300 --regime leo --method closed)
  cavoid_cli_test(burn_too_early 2 "--from-h 1e151: leo orbit phase n t" --from-h 1e151 --regime leo --method closed)
  cavoid_cli_test(box_larger_than_orbit 2 "(--box-km 1e4,1,1) is not smaller than the orbit radius a = 7178.137 km"
    --regime leo --box-km 1e4,1,1 --method closed)
  cavoid_cli_test(step_below_rounding 2 "--step-s 1e-9 is too small to separate burn times"
    --from-h 1e8 --to-h 99999999.9999 --step-s 1e-9 --regime leo --method closed)
  # Class 8: messages quote the option as typed; every regime's warning; no "worst gap" without a certified point.
  cavoid_cli_test(altitude_beyond_moon 2 "--altitude-km 1e308 is beyond the Moon's mean distance" --altitude-km 1e308 --regime leo)
  cavoid_cli_test(window_reversed 2 "--to-h 20 is earlier than --from-h 1" --from-h 1 --to-h 20)
  # Exit 3 promises a complete CSV: these check that it is there, with every row.
  function(cavoid_cli_complete_test name expect_exit expect_text expect_rows)
    add_test(NAME cli.cavoid-sweep.${name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cavoid-sweep> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/cavoid-sweep/${name}
              -DEXPECT_EXIT=${expect_exit} "-DEXPECT_TEXT=${expect_text}" -DOUT_FILE=sweep.csv -DEXPECT_ROWS=${expect_rows}
              "-DARGS=${ARGN};--out;sweep.csv" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_complete.cmake)
  endfunction()
  # LEO is partly reachable within 0.1 m/s, GEO not at all: both regimes warn (once only the first did).
  cavoid_cli_complete_test(warning_for_every_regime_leo 3 "leo: NLopt was not certified at" 26
    --dv-max-mps 0.1 --from-h 2 --to-h 0.05 --step-s 600)
  cavoid_cli_complete_test(warning_for_every_regime_geo 3 "geo: NLopt was not certified at 13 of 13 points" 26
    --dv-max-mps 0.1 --from-h 2 --to-h 0.05 --step-s 600)
  cavoid_cli_complete_test(no_gap_without_certified_point 3 "0/13 certified (no certified point, so no gap to report)" 26
    --dv-max-mps 0.1 --from-h 2 --to-h 0.05 --step-s 600)
  # Class 9: options that would be silently ignored are errors.
  cavoid_cli_test(mass_without_thruster 2 "--mass-kg requires --thruster" --mass-kg 5)
  cavoid_cli_test(altitude_with_both_regimes 2 "choose one regime with --regime leo or --regime geo" --altitude-km 500)
  cavoid_cli_test(box_with_both_regimes 2 "--box-km 1,1,1 sets one orbit or box, but --regime is both" --box-km 1,1,1)
  cavoid_cli_test(seed_with_closed 2 "--seed 3 applies only to NLopt, but --method is closed" --method closed --seed 3)
  cavoid_cli_test(help_limits 0 "at most 10000000 rows in all" --help)
  cavoid_cli_test(help_exit_4 0 "4 when, with NLopt, no burn time can leave the box" --help)
  # Restitution: columns, the joint optimum, bad windows, the grid limit.
  set(restitution_geo --regime geo --from-h 2 --to-h 1 --step-s 1800 --method closed --quiet --out -)
  cavoid_cli_test(restitution_faster_than_light 2 "at or above the speed of light" --regime leo --method closed --step-s 3600 --restitution-after-h 0 --restitution-within-h 1e-9 --out r.csv)
  cavoid_cli_test(restitution_columns 0
    "t_return_1_after_tca_s,dv_return_1_radial_mps,dv_return_1_intrack_mps,dv_return_1_crosstrack_mps,t_return_2_after_tca_s,dv_return_2_radial_mps,dv_return_2_intrack_mps,dv_return_2_crosstrack_mps,dv_return_total_mps,dv_total_mps,return_status"
    ${restitution_geo} --restitution-after-h 0.5 --restitution-within-h 12)
  cavoid_cli_test(restitution_propellant_total 0 "return_status,propellant_total_kg"
    ${restitution_geo} --restitution-after-h 0.5 --restitution-within-h 12 --thruster solid)
  cavoid_cli_test(restitution_optimise_total 0 "avoidance burn minimising the total"
    --regime geo --from-h 1 --to-h 1 --method closed --restitution-after-h 0.5 --restitution-within-h 12 --optimise-total --out -)
  cavoid_cli_test(restitution_before_tca 2 "--restitution-after-h -1 is before TCA"
    --restitution-after-h -1 --restitution-within-h 12 --out r.csv)
  cavoid_cli_test(restitution_empty_window 2 "--restitution-within-h 0 gives an empty return window"
    --restitution-after-h 1 --restitution-within-h 0 --out r.csv)
  cavoid_cli_test(restitution_negative_window 2 "--restitution-within-h -3 gives an empty return window"
    --restitution-after-h 1 --restitution-within-h -3 --out r.csv)
  cavoid_cli_test(restitution_nan 2 "'nan' is not finite" --restitution-after-h nan --restitution-within-h 1 --out r.csv)
  cavoid_cli_test(restitution_after_overflows 2 "--restitution-after-h 1e308 is too large"
    --restitution-after-h 1e308 --restitution-within-h 12 --out r.csv)
  cavoid_cli_test(restitution_within_overflows 2 "--restitution-within-h 1e308 is too large"
    --restitution-after-h 1 --restitution-within-h 1e308 --out r.csv)
  cavoid_cli_test(restitution_within_unresolvable 2 "--restitution-within-h 1e-300 is too short"
    --restitution-after-h 1 --restitution-within-h 1e-300 --out r.csv)
  cavoid_cli_test(restitution_after_alone 2 "--restitution-after-h requires --restitution-within-h"
    --restitution-after-h 1 --out r.csv)
  cavoid_cli_test(optimise_total_alone 2 "--optimise-total requires --restitution-after-h" --optimise-total --out r.csv)
  cavoid_cli_test(restitution_window_too_long 2 "max_grid_intervals = 3000; use a shorter window"
    --regime leo --restitution-after-h 0 --restitution-within-h 1000 --out r.csv)
  # A window exactly one LEO orbit long (1.6812259990452816 h, a singular transfer time): the
  # search skips the singular transfer times and succeeds.
  cavoid_cli_test(restitution_singular_window_length 0 ",ok"
    --regime leo --from-h 1 --to-h 1 --method closed --restitution-after-h 0 --restitution-within-h 1.6812259990452816 --quiet --out -)

  # Where --out writes: devices, FIFOs, links, modes, long names, signals.
  find_program(CAVOID_BASH bash)
  if(CAVOID_BASH)
    foreach(output_case IN ITEMS dev_null dev_full fifo stdout_link stdout_dash symlink mode_kept owner_kept hard_link
                                 long_name empty_path directory interrupted_new interrupted_existing interrupted_sigint)
      add_test(NAME cli.cavoid-sweep.output.${output_case}
        COMMAND ${CAVOID_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/output_targets.sh $<TARGET_FILE:cavoid-sweep>
                ${CMAKE_CURRENT_BINARY_DIR}/cli/output/${output_case} ${output_case})
      set_tests_properties(cli.cavoid-sweep.output.${output_case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
    endforeach()
  endif()

  # ---- cavoid-cdm: every failure exits non-zero, names the problem, writes nothing ----
  set(cdm_bad ${CAVOID_CDM_DATA_DIR}/fixtures/bad)
  set(cdm_real ${CAVOID_CDM_DATA_DIR}/cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm)
  set(cdm_alfano ${CAVOID_CDM_DATA_DIR}/alfano-2009/AlfanoTestCase01.cdm)
  function(cdm_cli_test name expect_exit expect_text)
    cavoid_cli_test_of(cavoid-cdm ${name} ${expect_exit} "${expect_text}" ${ARGN})
  endfunction()
  function(cdm_cli_keeps_output name expect_exit expect_text)
    add_test(NAME cli.cavoid-cdm.keeps_output.${name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cavoid-cdm>
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/cavoid-cdm/keeps_output.${name}
              -DEXPECT_EXIT=${expect_exit} "-DEXPECT_TEXT=${expect_text}" "-DARGS=${ARGN}"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_keeps_output.cmake)
  endfunction()
  cdm_cli_test(help 0 "covariance_remediated" --help)
  cdm_cli_test(plan_help 0 "not_needed" plan --help)
  cdm_cli_test(tradespace_help 0 "pc_optimal_direction" tradespace --help)
  cdm_cli_test(no_subcommand 2 "subcommand")
  cdm_cli_test(pc_columns 0 "file,message_id,tca_utc,object1,object2,ref_frame,miss_m,relative_speed_mps,hbr_m,pc,covariance_remediated" pc ${cdm_real})
  cdm_cli_test(pc_value 0 ",10,0.0015591439922" pc ${cdm_real})
  # The Pc methods: the appended method, usage, dilution and Monte Carlo columns; the warning.
  cdm_cli_test(pc_method_columns 0
    "hbr_source,pc_method,pc_recommended,nc2d,nc3d,usage_violations,pc_max_dilution,dilution_scale_at_max,diluted\n"
    pc ${cdm_real})
  cdm_cli_test(pc_method_2d_row 0 ",comment,2d,0.0015591439922" pc ${cdm_real})
  # Nc2D recommended where the 2-D checks flag and Nc2D's own bounds hold (CARA's Nc2D 4.7301511e-5).
  cdm_cli_test(pc_nc2d_row 0 ",nc2d,4.7303584"
    pc ${CAVOID_CDM_DATA_DIR}/cara-pc/000020580_conj_000002017_20230613_001923_20230608_063715.cdm)
  cdm_cli_test(pc_usage_warning 0 "000048901_conj_000048903_20211220_012535_20211215_145954.cdm: the 2-D Pc's assumptions fail (extended;offset;inaccurate)"
    pc ${CAVOID_CDM_DATA_DIR}/cara-pc/000048901_conj_000048903_20211220_012535_20211215_145954.cdm)
  cdm_cli_test(pc_monte_carlo_columns 0 "diluted,pc_mc,pc_mc_lo95,pc_mc_hi95,mc_hits,mc_trials\n"
    pc ${cdm_real} --monte-carlo --mc-accuracy 0.5 --threads 1)
  cdm_cli_test(pc_monte_carlo_needs_flag 2 "--seed requires --monte-carlo" pc ${cdm_real} --seed 3)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cli/empty_cdm_dir)
  cdm_cli_test(pc_empty_directory 0 "warning: no CDM among the inputs" pc ${CMAKE_CURRENT_BINARY_DIR}/cli/empty_cdm_dir)
  # --files-from takes one LIST: a FILE after it stays a FILE (it was read as a second list).
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/cli/plan_list.txt "${cdm_real}\n")
  cdm_cli_test(pc_files_from_then_file 0 "second_secondary.cdm,cavoid_test" pc --files-from ${CMAKE_CURRENT_BINARY_DIR}/cli/plan_list.txt ${CAVOID_CDM_DATA_DIR}/fixtures/several/second_secondary.cdm)
  cdm_cli_keeps_output(pc_files_from_missing 2 "--files-from: File does not exist: no-such-list" pc --files-from no-such-list --out @OUT@)
  cdm_cli_test(pc_monte_carlo_bad_accuracy 2 "--mc-accuracy" pc ${cdm_real} --monte-carlo --mc-accuracy -1)
  cdm_cli_test(pc_cara_miss 0 ",0.00155914034873" pc --miss cara ${cdm_real})
  cdm_cli_test(pc_user_hbr 0 ",user" pc --hbr-m 15 ${cdm_alfano})
  cdm_cli_test(plan_columns 0 "t_before_tca_s,dv_min_mps,dv_radial_mps,dv_intrack_mps,dv_crosstrack_mps,pc_before,pc_after,miss_before_m,miss_after_m,status,propellant_kg" plan ${cdm_real} --from-h 6 --to-h 6 --thruster monopropellant --mass-kg 500)
  cdm_cli_test(plan_one_row_ok 0 ",ok" plan ${cdm_real} --from-h 6 --to-h 6)
  # --pc-method: 2d where the 2-D Pc holds; 000048901... (2-D Pc 4e-168) sized on Nc3D.
  set(cdm_48901 ${CAVOID_CDM_DATA_DIR}/cara-pc/000048901_conj_000048903_20211220_012535_20211215_145954.cdm)
  cdm_cli_test(plan_pc_method_auto_2d 0 ",ok,j2,9.99" plan ${cdm_real} --from-h 6 --to-h 6)
  cdm_cli_test(plan_pc_method_auto_2d_column 0 ",2d\n" plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw)
  cdm_cli_test(plan_pc_method_unknown 2 "--pc-method" plan ${cdm_real} --pc-method 4d --out plan.csv)
  cdm_cli_test(plan_pc_method_sweep 2 "--pc-method auto (nc3d for this CDM) plans one burn time" plan ${cdm_48901} --out plan.csv)
  # Exit 3 (uncertified: minimality not proven) with the complete one-row CSV.
  add_test(NAME cli.cavoid-cdm.plan_pc_method_nc3d_48901
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cavoid-cdm> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/cavoid-cdm/plan_pc_method_nc3d_48901
            -DEXPECT_EXIT=3 "-DEXPECT_TEXT=t = 3600 s: uncertified: nc3d burn" -DOUT_FILE=plan.csv -DEXPECT_ROWS=1
            "-DARGS=plan;${cdm_48901};--max-pc;1e-6;--from-h;1;--to-h;1;--out;plan.csv" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_complete.cmake)
  cdm_cli_test(plan_not_needed 0 ",not_needed" plan ${cdm_real} --max-pc 0.01 --from-h 2 --to-h 2)
  cdm_cli_test(plan_best 0 ",ok" plan ${cdm_real} --from-h 12 --to-h 1 --best)
  cdm_cli_test(plan_object2_min_miss 0 ",ok" plan ${cdm_real} --min-miss-m 1000 --manoeuvring-object 2 --from-h 3 --to-h 3)
  cdm_cli_test(tradespace_runs 0 "dv_min_mps,threshold_pc,status" tradespace ${cdm_real} --from-h 2 --to-h 1 --step-s 1800 --dv-points 3)
  # A step that implies more than the 1e7-row limit is refused before any work.
  cdm_cli_test(plan_row_limit 2 "more than the limit of 10000000 rows" plan ${cdm_real} --step-s 1e-9)
  cdm_cli_test(plan_best_row_limit 2 "more than the limit of 10000000 rows" plan ${cdm_real} --step-s 1e-9 --best)
  cdm_cli_test(tradespace_row_limit 2 "more than the limit of 10000000 rows" tradespace ${cdm_real} --step-s 1e-9)
  cdm_cli_test(empty_file 2 "empty.cdm:1: empty file" pc ${cdm_bad}/empty.cdm --out pc.csv)
  cdm_cli_test(binary_file 2 "binary.cdm:1: binary data" pc ${cdm_bad}/binary.cdm --out pc.csv)
  cdm_cli_test(truncated_file 2 "truncated.cdm:61: OBJECT" pc ${cdm_bad}/truncated.cdm --out pc.csv)
  cdm_cli_test(missing_tca 2 "TCA: missing" pc ${cdm_bad}/no_tca.cdm --out pc.csv)
  cdm_cli_test(missing_object 2 "no OBJECT2 block" plan ${cdm_bad}/no_object2.cdm --out plan.csv)
  cdm_cli_test(two_object1 2 "a second OBJECT1 block" pc ${cdm_bad}/two_object1.cdm --out pc.csv)
  cdm_cli_test(non_numeric 2 "non_numeric.cdm:54: X: not a number" pc ${cdm_bad}/non_numeric.cdm --out pc.csv)
  cdm_cli_test(nan_value 2 "nan_value.cdm:54: X: NaN" pc ${cdm_bad}/nan_value.cdm --out pc.csv)
  cdm_cli_test(infinite_value 2 "inf_value.cdm:54: X: infinite" pc ${cdm_bad}/inf_value.cdm --out pc.csv)
  cdm_cli_test(negative_variance 2 "CR_R: negative variance" pc ${cdm_bad}/negative_variance.cdm --out pc.csv)
  cdm_cli_test(unknown_frame 2 "REF_FRAME: 'TEME'" pc ${cdm_bad}/unknown_frame.cdm --out pc.csv)
  cdm_cli_test(no_hbr 2 "no hard-body radius" pc ${cdm_bad}/no_hbr.cdm --out pc.csv)
  # A good file before a bad one: the whole run fails and writes nothing.
  cdm_cli_test(good_then_bad 2 "negative variance" pc ${cdm_real} ${cdm_bad}/negative_variance.cdm --out pc.csv)
  cdm_cli_test(max_pc_zero 2 "--max-pc" plan ${cdm_real} --max-pc 0 --out plan.csv)
  cdm_cli_test(max_pc_one 2 "--max-pc" plan ${cdm_real} --max-pc 1 --out plan.csv)
  cdm_cli_test(max_pc_above_one 2 "not in the open interval (0, 1)" plan ${cdm_real} --max-pc 1.5 --out plan.csv)
  cdm_cli_test(max_pc_nan 2 "--max-pc" plan ${cdm_real} --max-pc nan --out plan.csv)
  cdm_cli_test(max_pc_hex 2 "--max-pc" plan ${cdm_real} --max-pc 0x1p-10 --out plan.csv)
  cdm_cli_test(negative_hbr 2 "--hbr-m" pc --hbr-m -1 ${cdm_real} --out pc.csv)
  cdm_cli_test(negative_miss 2 "--min-miss-m" plan ${cdm_real} --min-miss-m -5 --out plan.csv)
  cdm_cli_test(max_pc_and_min_miss 2 "excludes" plan ${cdm_real} --max-pc 1e-5 --min-miss-m 5 --out plan.csv)
  cdm_cli_test(window_reversed 2 "--from-h = 1 is below --to-h = 6" plan ${cdm_real} --from-h 1 --to-h 6 --out plan.csv)
  cdm_cli_test(object_3 2 "--manoeuvring-object" plan ${cdm_real} --manoeuvring-object 3 --out plan.csv)
  cdm_cli_test(missing_file 2 "nonexistent.cdm" pc nonexistent.cdm --out pc.csv)
  cdm_cli_test(unknown_thruster 2 "warp" plan ${cdm_real} --thruster warp --out plan.csv)
  cdm_cli_test(unwritable_output 1 "cannot open" pc ${cdm_real} --out /nonexistent-dir/x.csv)
  # ---- cavoid-cdm plan with the return to the reference ----
  function(cdm_cli_csv_test name nonempty value_column column_value)
    add_test(NAME cli.cavoid-cdm.${name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cavoid-cdm> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/cavoid-cdm/${name}
              -DEXPECT_EXIT=0 -DEXPECT_TEXT=t_before_tca_s "-DNONEMPTY=${nonempty}" -DVALUE_COLUMN=${value_column}
              -DCOLUMN_VALUE=${column_value} "-DARGS=${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_csv.cmake)
  endfunction()
  set(cdm_return --restitution-after-h 0.5 --restitution-within-h 12)
  set(return_columns "t_return_1_after_tca_s,dv_return_1_radial_mps,dv_return_1_intrack_mps,dv_return_1_crosstrack_mps,t_return_2_after_tca_s,dv_return_2_radial_mps,dv_return_2_intrack_mps,dv_return_2_crosstrack_mps,dv_return_total_mps,dv_total_mps,return_status")
  cdm_cli_test(plan_help_restitution 0 "--restitution-within-h" plan --help)
  # The existing columns first and unchanged, then the return's, as cavoid-sweep writes them.
  cdm_cli_test(plan_restitution_columns 0
    "t_before_tca_s,dv_min_mps,dv_radial_mps,dv_intrack_mps,dv_crosstrack_mps,pc_before,pc_after,miss_before_m,miss_after_m,status,propellant_kg,${return_columns},propellant_total_kg"
    plan ${cdm_real} --from-h 6 --to-h 6 --thruster monopropellant --mass-kg 500 ${cdm_return})
  cdm_cli_test(plan_restitution_nlopt_columns 0 "status,dv_nlopt_mps,nlopt_status,${return_columns},pc_method\n"
    plan ${cdm_real} --from-h 6 --to-h 6 --nlopt --dynamics cw ${cdm_return})
  cdm_cli_csv_test(plan_restitution_rows "${return_columns},propellant_total_kg" return_status ok
    plan ${cdm_real} --from-h 3 --to-h 1 --step-s 3600 --thruster monopropellant ${cdm_return})
  cdm_cli_csv_test(plan_restitution_optimise_total "dv_min_mps,dv_total_mps" status ok
    plan ${cdm_real} --from-h 1 --to-h 1 --optimise-total ${cdm_return})
  cdm_cli_csv_test(plan_restitution_best "dv_min_mps,dv_total_mps" return_status ok
    plan ${cdm_real} --from-h 12 --to-h 1 --best ${cdm_return})
  cdm_cli_csv_test(plan_restitution_best_total "dv_min_mps,dv_total_mps" return_status ok
    plan ${cdm_real} --from-h 2 --to-h 1 --best --optimise-total ${cdm_return})
  cdm_cli_csv_test(plan_restitution_not_needed "dv_total_mps" status not_needed
    plan ${cdm_real} --max-pc 0.01 --from-h 2 --to-h 2 ${cdm_return})
  # Without the options the output is what it was (no return columns).
  cdm_cli_test(plan_without_restitution 0 "miss_before_m,miss_after_m,status,pc_method\n21600," plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw)
  # ---- --dynamics: j2 by default, its verification columns appended ----
  set(dynamics_columns "status,dynamics,pc_after_verified,miss_after_verified_m,tca_shift_s,verify_iterations,pc_method\n21600,")
  cdm_cli_test(plan_dynamics_default_j2 0 "${dynamics_columns}" plan ${cdm_real} --from-h 6 --to-h 6)
  cdm_cli_test(plan_dynamics_j2_row 0 ",ok,j2,9.99" plan ${cdm_real} --from-h 6 --to-h 6 --dynamics j2)
  cdm_cli_test(plan_dynamics_kepler_row 0 ",ok,kepler,9.99" plan ${cdm_real} --from-h 6 --to-h 6 --dynamics kepler)
  cdm_cli_test(plan_dynamics_unknown 2 "--dynamics" plan ${cdm_real} --dynamics sgp4 --out plan.csv)
  cdm_cli_test(plan_dynamics_with_joint_return 2 "--dynamics j2 with --optimise-total (the joint avoidance + return optimum) is not implemented"
    plan ${cdm_real} --dynamics j2 --restitution-after-h 1 --restitution-within-h 6 --optimise-total --out plan.csv)
  # kepler / j2 with a return: from the refined burn, Newton-corrected on the nonlinear arrival.
  cdm_cli_csv_test(plan_dynamics_j2_return "dv_return_total_mps,pc_after_verified" return_status ok
    plan ${cdm_real} --from-h 6 --to-h 2 --step-s 7200 --restitution-after-h 1 --restitution-within-h 6)
  cdm_cli_csv_test(plan_dynamics_kepler_return "dv_return_total_mps,pc_after_verified" dynamics kepler
    plan ${cdm_real} --from-h 6 --to-h 6 --dynamics kepler --restitution-after-h 1 --restitution-within-h 6 --best)
  # A return with the operational constraints (one FILE): after the constrained burn; a row with
  # no burn (not_needed under --trigger-pc, blackout) has empty return cells and return_status
  # repeating its status; --optimise-total does not combine (exit 2).
  cdm_cli_test(plan_restitution_trigger_not_needed 0 ",not_needed,,,,,,,,,,,not_needed,2d\n"
    plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw --max-pc 1e-5 --trigger-pc 2.3e-3 ${cdm_return})
  cdm_cli_test(plan_restitution_trigger_not_needed_j2 0 ",not_needed,,,,,,,,,,,not_needed,j2,"
    plan ${cdm_real} --from-h 6 --to-h 6 --max-pc 1e-5 --trigger-pc 2.3e-3 ${cdm_return})
  # kepler / j2: a not_needed row under the trigger is verified against the trigger (Pc 1.56e-3
  # between the target 1e-5 and the trigger 2.3e-3 needs no burn): exit 0, not 3.
  cdm_cli_test(plan_trigger_not_needed_j2 0 ",not_needed,j2,"
    plan ${cdm_real} --from-h 6 --to-h 6 --max-pc 1e-5 --trigger-pc 2.3e-3)
  cdm_cli_test(plan_trigger_not_needed_execution_error_kepler 0 ",not_needed,kepler,"
    plan ${cdm_real} --from-h 6 --to-h 6 --max-pc 1e-5 --trigger-pc 2.3e-3 --dynamics kepler --execution-error-pct 5 --pointing-error-deg 1)
  cdm_cli_test(plan_restitution_blackout_rows 0 ",blackout,,,,,,,,,,,blackout,2d\n"
    plan ${cdm_real} --from-h 9 --to-h 3 --step-s 3600 --dynamics cw --max-pc 1e-5 --blackout-h 8,4 ${cdm_return})
  cdm_cli_test(plan_restitution_blackout_rows_j2 0 ",blackout,,,,,,,,,,,blackout,j2,,,,,2d\n"
    plan ${cdm_real} --from-h 9 --to-h 3 --step-s 3600 --max-pc 1e-5 --trigger-pc 1e-4 --blackout-h 8,4 --thrust-axis intrack ${cdm_return})
  cdm_cli_csv_test(plan_restitution_axis_cw "${return_columns}" dv_intrack_mps 0
    plan ${cdm_real} --from-h 6 --to-h 2 --step-s 7200 --dynamics cw --thrust-axis radial ${cdm_return})
  cdm_cli_csv_test(plan_restitution_axis_j2 "${return_columns},pc_after_verified" dv_radial_mps 0
    plan ${cdm_real} --from-h 6 --to-h 2 --step-s 7200 --thrust-axis intrack ${cdm_return})
  cdm_cli_csv_test(plan_restitution_axis_kepler_best "${return_columns},pc_after_verified" dv_crosstrack_mps 0
    plan ${cdm_real} --from-h 9 --to-h 3 --best --dynamics kepler --thrust-axis intrack --blackout-h 9,7 ${cdm_return})
  # The unconstrained best time is 9 h (the window's edge): blacked out, --best picks another.
  cdm_cli_csv_test(plan_restitution_best_blackout "${return_columns}" status ok
    plan ${cdm_real} --from-h 9 --to-h 3 --best --dynamics cw --max-pc 1e-5 --blackout-h 9,7 ${cdm_return})
  cdm_cli_test(plan_restitution_optimise_total_axis 2 "--optimise-total (the joint avoidance + return optimum) with --trigger-pc, --blackout-h or --thrust-axis is not implemented"
    plan ${cdm_real} --from-h 1 --to-h 1 --dynamics cw --thrust-axis radial --optimise-total ${cdm_return} --out plan.csv)
  cdm_cli_test(plan_restitution_blackout_everything 4 "inside a blackout window"
    plan ${cdm_real} --from-h 9 --to-h 3 --dynamics cw --blackout-h 2,10 ${cdm_return} --out plan.csv)
  cdm_cli_test(plan_restitution_execution_error_refused 2 "a return (--restitution-*) does not take --execution-error-pct"
    plan ${cdm_real} --from-h 1 --to-h 1 --thrust-axis radial --execution-error-pct 5 ${cdm_return} --out plan.csv)
  cdm_cli_test(plan_oem_one_burn 0 ",ok,j2," plan ${cdm_real} --from-h 2 --to-h 2 --oem plan.oem)
  cdm_cli_test(plan_oem_needs_dynamics 2 "--oem needs --dynamics kepler or j2" plan ${cdm_real} --from-h 2 --to-h 2 --dynamics cw --oem plan.oem)
  cdm_cli_test(plan_oem_one_row 2 "--oem writes one burn" plan ${cdm_real} --from-h 3 --to-h 2 --oem plan.oem)
  # ---- the burn's execution error in the Pc: uncertified, exit 3 ----
  set(exec_options --execution-error-pct 5 --pointing-error-deg 1)
  function(cdm_cli_uncertified_test name expect_text)
    add_test(NAME cli.cavoid-cdm.${name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cavoid-cdm> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/cavoid-cdm/${name}
              -DEXPECT_EXIT=3 "-DEXPECT_TEXT=${expect_text}" "-DARGS=${ARGN}"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_uncertified.cmake)
  endfunction()
  cdm_cli_uncertified_test(plan_execution_error_row ",uncertified,5,1,9.86" plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw ${exec_options})
  cdm_cli_uncertified_test(plan_execution_error_columns "verify_iterations,execution_error_pct,pointing_error_deg,pc_after_without_execution_error,pc_method\n21600,"
    plan ${cdm_real} --from-h 6 --to-h 6 ${exec_options})
  cdm_cli_uncertified_test(plan_execution_error_says_uncertified "not certified as the global minimum"
    plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw ${exec_options})
  cdm_cli_test(plan_execution_error_zero 0 "miss_before_m,miss_after_m,status,pc_method\n21600,"
    plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw --execution-error-pct 0 --pointing-error-deg 0)
  # The operational constraints under --pc-method nc2d/nc3d (pc_method_constraints.hpp), on
  # 000020580... (Nc2D 4.73e-5, 2-D Pc 1.86e-5): the trigger decides on Nc2D (its value checked against CARA in nc2d.test.cpp).
  set(cdm_20580 ${CAVOID_CDM_DATA_DIR}/cara-pc/000020580_conj_000002017_20230613_001923_20230608_063715.cdm)
  set(nc2d_plan plan ${cdm_20580} --pc-method nc2d --max-pc 1e-5 --from-h 1 --to-h 1)
  cdm_cli_test(plan_pc_method_trigger_not_needed 0 ",12303.331537651538,12303.331537651538,not_needed,nc2d"
    ${nc2d_plan} --trigger-pc 5e-5)
  cdm_cli_uncertified_test(plan_pc_method_trigger_fires ",uncertified,nc2d\n" ${nc2d_plan} --trigger-pc 4e-5)
  cdm_cli_test(plan_pc_method_blackout_all 4 "(3600 s to 3600 s before TCA) is inside a blackout window"
    ${nc2d_plan} --blackout-h 0.5,2 --out plan.csv)
  cdm_cli_uncertified_test(plan_pc_method_blackout_elsewhere ",uncertified,nc2d\n" ${nc2d_plan} --blackout-h 2,3)
  cdm_cli_test(plan_pc_method_target_above_trigger 2 "the target --max-pc 1e-5 is above --trigger-pc 5e-6"
    ${nc2d_plan} --trigger-pc 5e-6 --out plan.csv)
  cdm_cli_uncertified_test(plan_pc_method_axis "nc2d burn along the axis" ${nc2d_plan} --thrust-axis intrack)
  cdm_cli_test(plan_pc_method_zero_axis 2 "--thrust-axis" ${nc2d_plan} --thrust-axis 0,0,0 --out plan.csv)
  # A burn of negative s along the radial axis: its in-track and cross-track cells are 0, not -0.
  cdm_cli_uncertified_test(plan_pc_method_axis_no_negative_zero ",-0.02965340427377793,0,0,4.73"
    ${nc2d_plan} --thrust-axis radial)
  cdm_cli_uncertified_test(plan_pc_method_execution_error
    "execution_error_pct,pointing_error_deg,pc_after_without_execution_error,pc_method\n3600,"
    ${nc2d_plan} --execution-error-pct 30 --pointing-error-deg 11.459)
  cdm_cli_uncertified_test(plan_pc_method_all_constraints ",uncertified,10,2,"
    ${nc2d_plan} --trigger-pc 4e-5 --blackout-h 2,3 --thrust-axis radial --execution-error-pct 10 --pointing-error-deg 2)
  cdm_cli_test(plan_execution_error_negative 2 "--execution-error-pct: '-1' is not >= 0" plan ${cdm_real} --execution-error-pct -1 --out plan.csv)
  cdm_cli_test(plan_pointing_error_nan 2 "--pointing-error-deg: 'nan' is not finite" plan ${cdm_real} --pointing-error-deg nan --out plan.csv)
  cdm_cli_test(plan_pointing_error_too_large 2 "--pointing-error-deg = 40 is invalid" plan ${cdm_real} --pointing-error-deg 40 --out plan.csv)
  cdm_cli_test(plan_execution_error_too_large 2 "--execution-error-pct = 150 is invalid" plan ${cdm_real} --execution-error-pct 150 --out plan.csv)
  cdm_cli_test(plan_execution_error_min_miss 2 "need a Pc threshold (--max-pc), not --min-miss-m"
    plan ${cdm_real} --min-miss-m 500 --execution-error-pct 5 --out plan.csv)
  # With the operational constraints (one FILE): blackout rows, the trigger, the axis.
  cdm_cli_uncertified_test(plan_execution_error_axis_blackout ",blackout,5,1,,2d"
    plan ${cdm_real} --from-h 9 --to-h 3 --step-s 3600 --dynamics cw --max-pc 1e-5 --trigger-pc 1e-4 --blackout-h 8,4 --thrust-axis intrack ${exec_options})
  cdm_cli_uncertified_test(plan_execution_error_axis_says "along the thrust axis: the first crossing on each sign"
    plan ${cdm_real} --from-h 6 --to-h 6 --max-pc 1e-5 --thrust-axis intrack ${exec_options})
  cdm_cli_test(plan_execution_error_trigger 0 ",not_needed,5,1,0.00155914"
    plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw --max-pc 1e-5 --trigger-pc 2.3e-3 ${exec_options})
  cdm_cli_keeps_output(plan_execution_error_blackout_everything 4 "inside a blackout window"
    plan ${cdm_real} --from-h 9 --to-h 3 --dynamics cw --blackout-h 2,10 ${exec_options} --out @OUT@)
  # Several FILEs with the execution error (each Pc_i or the aggregate): uncertified, exit 3;
  # kepler / j2 verified with the burn covariance in each Pc_i (the several-FILE j2 columns).
  set(exec_pair ${cdm_real} ${CAVOID_CDM_DATA_DIR}/fixtures/several/second_secondary.cdm)
  cdm_cli_uncertified_test(plan_execution_error_several_j2_columns "pc_after_2,dynamics,pc_after_verified,miss_after_verified_m,tca_shift_s,verify_iterations,execution_error_pct,pointing_error_deg,pc_after_without_execution_error\n21600,"
    plan ${exec_pair} --from-h 6 --to-h 6 --max-pc 1e-5 ${exec_options})
  cdm_cli_uncertified_test(plan_execution_error_several_kepler_aggregate_columns "pc_aggregate_after,dynamics,pc_after_verified,miss_after_verified_m,tca_shift_s,verify_iterations,pc_aggregate_after_verified,execution_error_pct,pointing_error_deg,pc_after_without_execution_error,pc_aggregate_after_without_execution_error\n21600,"
    plan ${exec_pair} --from-h 6 --to-h 6 --max-pc 1e-5 --aggregate-pc --dynamics kepler ${exec_options})
  cdm_cli_uncertified_test(plan_execution_error_several_kepler_axis_blackout ",blackout,false,0,,,kepler,,,,,5,1,\n"
    plan ${exec_pair} --from-h 6 --to-h 4 --step-s 3600 --max-pc 1e-5 --trigger-pc 1e-4 --thrust-axis intrack --blackout-h 4.5,5.5 --dynamics kepler ${exec_options})
  cdm_cli_keeps_output(plan_execution_error_several_j2_blackout_everything 4 "inside a blackout window"
    plan ${exec_pair} --from-h 9 --to-h 3 --blackout-h 2,10 ${exec_options} --out @OUT@)
  cdm_cli_uncertified_test(plan_execution_error_several_columns "pc_after_2,execution_error_pct,pointing_error_deg,pc_after_without_execution_error\n21600,"
    plan ${exec_pair} --from-h 6 --to-h 6 --max-pc 1e-5 --dynamics cw ${exec_options})
  cdm_cli_uncertified_test(plan_execution_error_several_says "in every Pc of 2 conjunctions: the best local minimum over burn directions"
    plan ${exec_pair} --from-h 6 --to-h 6 --max-pc 1e-5 --dynamics cw ${exec_options})
  cdm_cli_uncertified_test(plan_execution_error_aggregate_columns "pc_aggregate_after,execution_error_pct,pointing_error_deg,pc_after_without_execution_error,pc_aggregate_after_without_execution_error\n21600,"
    plan ${exec_pair} --from-h 6 --to-h 6 --max-pc 1e-5 --aggregate-pc --dynamics cw ${exec_options})
  cdm_cli_uncertified_test(plan_execution_error_several_axis_blackout ",blackout,false,0,,,5,1,\n"
    plan ${exec_pair} --from-h 6 --to-h 4 --step-s 3600 --max-pc 1e-5 --trigger-pc 1e-4 --thrust-axis intrack --blackout-h 4.5,5.5 --dynamics cw ${exec_options})
  cdm_cli_uncertified_test(plan_execution_error_several_axis_says "(aggregate): the first crossing on each sign along the thrust axis"
    plan ${exec_pair} --from-h 6 --to-h 6 --max-pc 1e-5 --aggregate-pc --thrust-axis intrack --dynamics cw ${exec_options})
  cdm_cli_test(plan_execution_error_several_trigger 0 ",not_needed,"
    plan ${exec_pair} --from-h 6 --to-h 6 --max-pc 1e-5 --trigger-pc 0.5 --dynamics cw ${exec_options})
  cdm_cli_keeps_output(plan_execution_error_several_blackout_everything 4 "inside a blackout window"
    plan ${exec_pair} --from-h 9 --to-h 3 --dynamics cw --blackout-h 2,10 ${exec_options} --out @OUT@)
  cdm_cli_test(plan_execution_error_nlopt 2 "--nlopt does not take" plan ${cdm_real} --nlopt --execution-error-pct 5 --out plan.csv)
  cdm_cli_test(tradespace_dynamics_kepler 0 "dv_min_mps,threshold_pc,status" tradespace ${cdm_real} --from-h 2 --to-h 1 --step-s 1800 --dv-points 3 --dynamics kepler)
  # kepler / j2: each time's minimum burn verified and refined as plan does (docs/dynamics.md).
  cdm_cli_test(tradespace_dynamics_j2_columns 0 "threshold_pc,status,dv_min_verified_mps,dynamics,pc_after_verified,miss_after_verified_m,tca_shift_s,verify_iterations\n7200,"
    tradespace ${cdm_real} --from-h 2 --to-h 1 --step-s 1800 --dv-points 3)
  cdm_cli_test(tradespace_dynamics_cw_columns 0 "threshold_pc,status\n7200," tradespace ${cdm_real} --from-h 2 --to-h 1 --step-s 1800 --dv-points 3 --dynamics cw)
  function(tradespace_matches_plan name)
    add_test(NAME cli.cavoid-cdm.tradespace_matches_plan.${name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cavoid-cdm> -DFILE=${cdm_real}
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/cavoid-cdm/tradespace_matches_plan.${name} "-DARGS=${ARGN}"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_tradespace_matches_plan.cmake)
  endfunction()
  tradespace_matches_plan(j2 --from-h 48 --to-h 2 --step-s 82800 --dynamics j2)
  tradespace_matches_plan(kepler --from-h 6 --to-h 2 --step-s 14400 --dynamics kepler)
  cdm_cli_test(plan_restitution_before_tca 2 "--restitution-after-h -1 is before TCA"
    plan ${cdm_real} --restitution-after-h -1 --restitution-within-h 12 --out plan.csv)
  cdm_cli_test(plan_restitution_empty_window 2 "--restitution-within-h 0 gives an empty return window"
    plan ${cdm_real} --restitution-after-h 1 --restitution-within-h 0 --out plan.csv)
  cdm_cli_test(plan_restitution_negative_window 2 "--restitution-within-h -3 gives an empty return window"
    plan ${cdm_real} --restitution-after-h 1 --restitution-within-h -3 --out plan.csv)
  cdm_cli_test(plan_restitution_nan 2 "'nan' is not finite"
    plan ${cdm_real} --restitution-after-h nan --restitution-within-h 1 --out plan.csv)
  cdm_cli_test(plan_restitution_after_alone 2 "--restitution-after-h requires --restitution-within-h"
    plan ${cdm_real} --restitution-after-h 1 --out plan.csv)
  cdm_cli_test(plan_optimise_total_alone 2 "--optimise-total requires --restitution-after-h"
    plan ${cdm_real} --optimise-total --out plan.csv)
  cdm_cli_test(plan_restitution_window_too_long 2 "--restitution-within-h 1000: return window"
    plan ${cdm_real} --restitution-after-h 0 --restitution-within-h 1000 --out plan.csv)
  cdm_cli_test(plan_restitution_several_files 2 "several CDMs"
    plan ${cdm_real} ${cdm_real} --restitution-after-h 0 --restitution-within-h 3 --out plan.csv)
  cdm_cli_keeps_output(restitution_bad_window 2 "empty return window"
    plan ${cdm_real} --restitution-after-h 1 --restitution-within-h 0 --out @OUT@)
  cdm_cli_keeps_output(bad_cdm 2 "negative variance" pc ${cdm_real} ${cdm_bad}/negative_variance.cdm --out @OUT@)
  cdm_cli_keeps_output(bad_option 2 "--max-pc" plan ${cdm_real} --max-pc 2 --out @OUT@)
  cdm_cli_keeps_output(no_hbr 2 "no hard-body radius" plan ${cdm_bad}/no_hbr.cdm --out @OUT@)
  # plan with several CDMs of the same manoeuvring object (synthetic copies of cdm_real with
  # another secondary and a later TCA; data/cdm/fixtures/several).
  set(cdm_several ${CAVOID_CDM_DATA_DIR}/fixtures/several)
  set(cdm_pair ${cdm_real} ${cdm_several}/second_secondary.cdm)
  cdm_cli_test(plan_several_columns 0 "t_before_tca_s,dv_min_mps,dv_radial_mps,dv_intrack_mps,dv_crosstrack_mps,pc_before,pc_after,miss_before_m,miss_after_m,status,certified_global,dv_lower_bound_mps,pc_after_1,pc_after_2" plan ${cdm_pair} --from-h 6 --to-h 6)
  cdm_cli_test(plan_several_propellant_columns 0 "miss_after_m,status,propellant_kg,certified_global,dv_lower_bound_mps,pc_after_1,pc_after_2" plan ${cdm_pair} --from-h 6 --to-h 6 --thruster monopropellant --mass-kg 500)
  cdm_cli_test(plan_several_ok 0 ",ok,true," plan ${cdm_pair} --from-h 6 --to-h 5 --step-s 1800)
  cdm_cli_test(plan_several_best 0 ",ok," plan ${cdm_pair} --from-h 1.5 --to-h 1 --best)
  cdm_cli_test(plan_several_help 0 "pc_after_1..pc_after_N" plan --help)
  cdm_cli_test(plan_several_other_primary 2 "has OBJECT_DESIGNATOR '000038771' but ${cdm_several}/other_primary.cdm has '000038772'" plan ${cdm_real} ${cdm_several}/other_primary.cdm --out plan.csv)
  cdm_cli_test(plan_several_window_at_tca 2 "--to-h" plan ${cdm_pair} --from-h 1 --to-h 0 --out plan.csv)
  cdm_cli_test(plan_several_nlopt 2 "--nlopt takes one FILE" plan ${cdm_pair} --nlopt --out plan.csv)
  # Under Nc2D the one-FILE options get the same refusal (it advised --pc-method 2d, which refuses them).
  cdm_cli_test(plan_several_nc2d_nlopt 2 "--nlopt takes one FILE" plan ${cdm_pair} --pc-method nc2d --nlopt --from-h 6 --to-h 6 --out plan.csv)
  cdm_cli_test(plan_several_nc2d_oem 2 "--oem takes one FILE" plan ${cdm_pair} --pc-method nc2d --oem p.oem --from-h 6 --to-h 6 --out plan.csv)
  # Several FILEs sized on Nc2D (pc_method_several.hpp): one burn time, uncertified, the columns.
  cdm_cli_uncertified_test(plan_several_nc2d_columns
    "certified_global,dv_lower_bound_mps,pc_after_1,pc_after_2,pc_method\n21600,"
    plan ${cdm_pair} --from-h 6 --to-h 6 --dynamics cw --pc-method nc2d)
  cdm_cli_uncertified_test(plan_several_nc2d_row ",uncertified,false,,"
    plan ${cdm_pair} --from-h 6 --to-h 6 --dynamics cw --pc-method nc2d)
  cdm_cli_uncertified_test(plan_several_nc2d_aggregate "pc_after_2,pc_aggregate_after,pc_method\n"
    plan ${cdm_pair} --from-h 6 --to-h 6 --dynamics cw --pc-method nc2d --aggregate-pc)
  cdm_cli_test(plan_several_nc2d_window 2 "plans one burn time"
    plan ${cdm_pair} --from-h 7 --to-h 6 --pc-method nc2d --out plan.csv)
  # The operational constraints for several FILEs under Nc2D (pc_method_several_constraints.hpp): the
  # pair's largest Nc2D before the burn is ~1.6e-3 (pc_method_several_constraints.test.cpp).
  set(several_nc2d plan ${cdm_pair} --from-h 6 --to-h 6 --dynamics cw --pc-method nc2d)
  cdm_cli_test(plan_several_nc2d_trigger_not_needed 0 ",not_needed,false,," ${several_nc2d} --trigger-pc 0.01)
  cdm_cli_uncertified_test(plan_several_nc2d_trigger_fires ",uncertified,false,,"
    ${several_nc2d} --trigger-pc 1e-4)
  cdm_cli_test(plan_several_nc2d_target_above_trigger 2 "is above --trigger-pc"
    ${several_nc2d} --max-pc 1e-4 --trigger-pc 1e-5 --out plan.csv)
  cdm_cli_test(plan_several_nc2d_blackout_all 4 "is inside a blackout window"
    ${several_nc2d} --blackout-h 5,7 --out plan.csv)
  cdm_cli_uncertified_test(plan_several_nc2d_blackout_elsewhere ",uncertified,false,,"
    ${several_nc2d} --blackout-h 1,2)
  cdm_cli_uncertified_test(plan_several_nc2d_axis "burn along the axis sized on the conjunctions' methods"
    ${several_nc2d} --thrust-axis intrack)
  cdm_cli_test(plan_several_nc2d_zero_axis 2 "--thrust-axis" ${several_nc2d} --thrust-axis 0,0,0 --out plan.csv)
  cdm_cli_uncertified_test(plan_several_nc2d_execution_error
    "pc_after_2,execution_error_pct,pointing_error_deg,pc_after_without_execution_error,pc_method\n21600,"
    ${several_nc2d} --execution-error-pct 5)
  cdm_cli_uncertified_test(plan_several_nc2d_all_constraints
    "pc_aggregate_after,execution_error_pct,pointing_error_deg,pc_after_without_execution_error,pc_aggregate_after_without_execution_error,pc_method\n21600,"
    ${several_nc2d} --aggregate-pc --trigger-pc 1e-4 --blackout-h 1,2 --thrust-axis intrack
    --execution-error-pct 10 --pointing-error-deg 2)
  cdm_cli_uncertified_test(plan_several_nc2d_all_constraints_row ",uncertified,false,,"
    ${several_nc2d} --aggregate-pc --trigger-pc 1e-4 --blackout-h 1,2 --thrust-axis intrack
    --execution-error-pct 10 --pointing-error-deg 2)
  # --pc-method auto with several FILEs: each FILE's recommended method. other_orbit_nc2d.cdm
  # (a relabelled copy of CARA 000043613_conj_000049557..., Nc2D recommended) with cdm_real
  # (2d): the method plan with 2d for FILE 1 (pc_before is its 2-D Pc 0.0015591439922, Nc2D
  # would be 0.0015591919833) and nc2d for FILE 2, pc_method 2d;nc2d.
  set(cdm_mixed ${cdm_real} ${cdm_several}/other_orbit_nc2d.cdm)
  cdm_cli_uncertified_test(plan_several_auto_mixed_column "pc_after_2,pc_method\n21600,"
    plan ${cdm_mixed} --from-h 6 --to-h 6 --dynamics cw)
  cdm_cli_uncertified_test(plan_several_auto_mixed_row ",0.0015591439922"
    plan ${cdm_mixed} --from-h 6 --to-h 6 --dynamics cw)
  cdm_cli_uncertified_test(plan_several_auto_mixed_methods ",2d;nc2d\n"
    plan ${cdm_mixed} --from-h 6 --to-h 6 --dynamics cw --aggregate-pc)
  cdm_cli_test(plan_several_auto_mixed_window 2
    "--pc-method auto with several FILEs (2d for ${cdm_real}, nc2d for ${cdm_several}/other_orbit_nc2d.cdm) plans one burn time"
    plan ${cdm_mixed} --from-h 7 --to-h 6 --out plan.csv)
  cdm_cli_test(plan_several_auto_mixed_nlopt 2 "--nlopt takes one FILE (plan was given several)"
    plan ${cdm_mixed} --from-h 6 --to-h 6 --nlopt --out plan.csv)
  cdm_cli_test(plan_several_auto_mixed_execution_error 2 "the FILEs' methods differ"
    plan ${cdm_mixed} --from-h 6 --to-h 6 --dynamics cw --execution-error-pct 5 --out plan.csv)
  # --pc-method 2d with that pair: the 2-D several-file plan, no pc_method column.
  cdm_cli_test(plan_several_auto_mixed_2d 0 ",ok,true,"
    plan ${cdm_mixed} --from-h 6 --to-h 6 --dynamics cw --pc-method 2d)
  # A failed row of the method plan (HBR 1e150 m: Nc2D does not converge before the burn): as
  # wide as the header, no inf / nan (pc_before empty, not known), miss_before_m the 2-D miss.
  add_test(NAME cli.cavoid-cdm.plan_several_nc2d_failed_row
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cavoid-cdm> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/cavoid-cdm/plan_several_nc2d_failed_row
            -DEXPECT_EXIT=3 "-DEXPECT_TEXT=conjunction 1's nc2d, conjunction 2's nc2d did not converge before the burn"
            -DNONEMPTY=miss_before_m -DVALUE_COLUMN=status -DCOLUMN_VALUE=failed
            "-DARGS=plan;${cdm_real};${cdm_several}/second_secondary.cdm;--from-h;6;--to-h;6;--dynamics;cw;--pc-method;nc2d;--aggregate-pc;--hbr-m;1e150"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_csv.cmake)
  cdm_cli_uncertified_test(plan_several_nc2d_failed_miss ",,138.36364240104558,,failed,false,,,,,nc2d\n"
    plan ${cdm_pair} --from-h 6 --to-h 6 --dynamics cw --pc-method nc2d --aggregate-pc --hbr-m 1e150)
  # A not_needed row with an execution error: the Pc without the error is the Pc before (no
  # burn), never nan.
  cdm_cli_test(plan_nc2d_not_needed_execution_error 0 ",not_needed,5,0,0.0015591919833343737,nc2d"
    plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw --max-pc 1e-5 --pc-method nc2d --trigger-pc 1e-2 --execution-error-pct 5)
  cdm_cli_test(plan_several_nc2d_not_needed_execution_error 0 ",not_needed,"
    plan ${cdm_pair} --from-h 6 --to-h 6 --dynamics cw --max-pc 1e-5 --pc-method nc2d --trigger-pc 1e-2 --execution-error-pct 5)
  # An axis whose components overflow the plain norm (1e308): the direction (1, 1, 0).
  cdm_cli_test(plan_axis_huge_components 0 ",ok,"
    plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw --thrust-axis 1e308,1e308,0)
  # The one-FILE method plan's failed row: pc_before empty (Nc2D not converged), not 0.
  # A burn along the thrust axis at or beyond the escape margin ((sqrt 2 - 1) n a, 3085 m/s) is
  # refused as the free planners refuse one (it was ok: 7878 m/s in-track 0.72 s before TCA with
  # a 5 km HBR); one FILE, and several FILEs (it was ok with certified_global true).
  cdm_cli_uncertified_test(plan_axis_beyond_escape_margin ",,,,,1,,147.81481867950538,,failed,2d\n"
    plan ${cdm_real} --from-h 0.0002 --to-h 0.0002 --hbr-m 5000 --dynamics cw --thrust-axis intrack)
  cdm_cli_uncertified_test(plan_several_axis_beyond_escape_margin ",,,,,1,,138.36364240104558,,failed,false,7877.89"
    plan ${cdm_pair} --from-h 0.0002 --to-h 0.0002 --hbr-m 5000 --dynamics cw --thrust-axis intrack)
  cdm_cli_uncertified_test(plan_nc2d_failed_row ",,,,,,,147.81481867950538,,failed,nc2d\n"
    plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw --pc-method nc2d --hbr-m 1e150)
  cdm_cli_keeps_output(plan_several_other_primary 2 "OBJECT_DESIGNATOR" plan ${cdm_real} ${cdm_several}/other_primary.cdm --out @OUT@)
  # Several FILEs under kepler / j2 (the default): the burn verified per conjunction (docs/dynamics.md).
  # kepler / j2, several FILEs: a not_needed row under the trigger is verified against the
  # trigger (the pair's largest Pc 2.62e-3, aggregate 4.18e-3, both between the target 1e-4 and
  # the trigger 5e-3, need no burn): exit 0, not 3.
  cdm_cli_test(plan_several_trigger_not_needed_j2 0 ",not_needed,true,0,"
    plan ${cdm_pair} --from-h 6 --to-h 6 --trigger-pc 5e-3)
  cdm_cli_test(plan_several_trigger_not_needed_aggregate_j2 0 ",not_needed,true,0,"
    plan ${cdm_pair} --from-h 6 --to-h 6 --trigger-pc 5e-3 --aggregate-pc)
  cdm_cli_test(plan_several_trigger_not_needed_execution_error_j2 0 ",not_needed,"
    plan ${cdm_pair} --from-h 6 --to-h 6 --trigger-pc 5e-3 --execution-error-pct 5)
  cdm_cli_test(plan_several_j2_columns 0 "pc_after_2,dynamics,pc_after_verified,miss_after_verified_m,tca_shift_s,verify_iterations" plan ${cdm_pair} --from-h 6 --to-h 6)
  cdm_cli_test(plan_several_j2_default 0 ",j2,9.99" plan ${cdm_pair} --from-h 6 --to-h 6)
  cdm_cli_test(plan_several_kepler 0 ",kepler," plan ${cdm_pair} --from-h 6 --to-h 6 --dynamics kepler)
  # A directory of the primary's CDMs (recursive; a README.txt beside them is not a CDM and is
  # skipped) plans as its files given in name order; an empty one is bad input.
  set(plan_dir ${CMAKE_CURRENT_BINARY_DIR}/cli/plan_cdm_dir)
  file(COPY ${cdm_real} DESTINATION ${plan_dir})
  file(COPY ${cdm_several}/second_secondary.cdm DESTINATION ${plan_dir}/later)
  file(WRITE ${plan_dir}/README.txt "not a CDM\n")
  cdm_cli_test(plan_directory 0 "21600,0.004418073583" plan ${plan_dir} --from-h 6 --to-h 6)
  cdm_cli_test(plan_files_from_then_file 0 "21600,0.004418073583" plan --files-from ${CMAKE_CURRENT_BINARY_DIR}/cli/plan_list.txt ${cdm_several}/second_secondary.cdm --from-h 6 --to-h 6)
  cdm_cli_keeps_output(plan_empty_directory 2 "no CDM in" plan ${CMAKE_CURRENT_BINARY_DIR}/cli/empty_cdm_dir --out @OUT@)
  # Operational constraints: trigger and target, blackouts, fixed axis, aggregate Pc.
  cdm_cli_test(plan_trigger_not_needed 0 "not_needed" plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw --max-pc 1e-5 --trigger-pc 2.3e-3)
  cdm_cli_test(plan_target_above_trigger 2 "--max-pc 1e-3 is above --trigger-pc 1e-4" plan ${cdm_real} --from-h 6 --to-h 6 --max-pc 1e-3 --trigger-pc 1e-4)
  cdm_cli_test(plan_blackout_rows 0 "28800,,,,,0.00155914399226" plan ${cdm_real} --from-h 9 --to-h 3 --step-s 3600 --dynamics cw --blackout-h 8,4)
  cdm_cli_keeps_output(plan_blackout_everything 4 "inside a blackout window" plan ${cdm_real} --from-h 9 --to-h 3 --dynamics cw --blackout-h 2,10 --out @OUT@)
  cdm_cli_keeps_output(plan_blackout_one_number 2 "--blackout-h '2': not two numbers" plan ${cdm_real} --dynamics cw --blackout-h 2 --out @OUT@)
  cdm_cli_keeps_output(plan_blackout_negative 2 "a negative time" plan ${cdm_real} --dynamics cw --blackout-h -1,3 --out @OUT@)
  cdm_cli_keeps_output(plan_thrust_axis_zero 2 "--thrust-axis" plan ${cdm_real} --thrust-axis 0,0,0 --out @OUT@)
  cdm_cli_test(plan_thrust_axis_intrack 0 ",0,-0.005103339" plan ${cdm_real} --from-h 6 --to-h 6 --dynamics cw --max-pc 1e-5 --thrust-axis intrack)
  cdm_cli_test(plan_aggregate_column 0 "pc_after_2,pc_aggregate_after" plan ${cdm_real} ${cdm_several}/second_secondary.cdm --from-h 6 --to-h 6 --max-pc 1e-5 --aggregate-pc)
  # Several FILEs with the constraints under kepler/j2 (j2 by default): verified, then pc_aggregate_after_verified.
  cdm_cli_test(plan_aggregate_j2_default 0 "pc_aggregate_after,dynamics,pc_after_verified,miss_after_verified_m,tca_shift_s,verify_iterations,pc_aggregate_after_verified\n21600,"
    plan ${cdm_real} ${cdm_several}/second_secondary.cdm --from-h 6 --to-h 6 --max-pc 1e-5 --aggregate-pc)
  cdm_cli_test(plan_aggregate_kepler 0 ",kepler,"
    plan ${cdm_real} ${cdm_several}/second_secondary.cdm --from-h 6 --to-h 6 --max-pc 1e-5 --aggregate-pc --dynamics kepler)
  cdm_cli_test(plan_several_axis_blackout_j2 0 ",blackout,false,0,,,j2,,,,\n"
    plan ${cdm_real} ${cdm_several}/second_secondary.cdm --from-h 6 --to-h 4 --step-s 3600 --max-pc 1e-5 --thrust-axis intrack --blackout-h 4.5,5.5)
  cdm_cli_test(plan_aggregate_cw_columns 0 "pc_after_2,pc_aggregate_after\n21600,"
    plan ${cdm_real} ${cdm_several}/second_secondary.cdm --from-h 6 --to-h 6 --max-pc 1e-5 --aggregate-pc --dynamics cw)
  cdm_cli_keeps_output(plan_aggregate_one_file 2 "--aggregate-pc needs several FILEs" plan ${cdm_real} --aggregate-pc --out @OUT@)

  charge_cli_test(help 0 "DURATIONS" --help)
  charge_cli_test(no_subcommand 2 "subcommand")
  charge_cli_test(plan_defaults 0 "t_A_s,t_B_s,t_II_s,t_III_s,mu_I_m3ps2,mu_II_m3ps2,Q_I_uC2,Q_II_uC2,Q_III_uC2,r_D_m,r_min_ideal_m,r_min_debye_m,exit_angle_debye_deg,J1_uC2,J2_uC2" plan)
  charge_cli_test(plan_compensated 0 "debye_compensated" plan --debye-m 50 --compensate-debye --sphere-radius-m 1)
  charge_cli_test(plan_optimize 0 "lower" plan --optimize j2)
  charge_cli_test(sweep_d 0 "d_m,solution" sweep --kind d --points 5)
  charge_cli_test(simulate 0 "r2_x_m" simulate --debye-m 50 --sample-s 60)
  charge_cli_test(simulate_cvode 0 "r2_x_m" simulate --debye-m 50 --sample-s 60 --integrator cvode)
  charge_cli_test(plan_integrator_cvode 0 "ideal,periapsis" plan --debye-m 50 --integrator cvode)
  charge_cli_test(plan_integrator_unknown 2 "--integrator" plan --debye-m 50 --integrator rk4 --out plan.csv)
  charge_cli_test(sweep_debye 0 "debye_m,r_min_m,exit_angle_deg,exit_speed_change_mps" sweep --kind debye --points 3 --log)
  charge_cli_test(sweep_debye_compensated 0 "extra_J2_uC2" sweep --kind debye --points 2 --compensate-debye)
  charge_cli_test(sweep_debye_reversed 2 "above its end" sweep --kind debye --from 100 --to 10 --out sweep.csv)
  charge_cli_test(sweep_debye_zero_points 2 "--points" sweep --kind debye --points 0 --out sweep.csv)
  charge_cli_test(sweep_debye_too_many_points 2 "--points" sweep --kind debye --points 1000001 --out sweep.csv)
  charge_cli_test(sweep_debye_negative 2 "--from" sweep --kind debye --from -5 --out sweep.csv)
  charge_cli_test(sweep_debye_nan 2 "--to" sweep --kind debye --to nan --out sweep.csv)
  charge_cli_test(sweep_log_needs_debye 2 "applies to --kind debye" sweep --kind mu-I --log --out sweep.csv)
  charge_cli_test(plan_robust 0 "debye_robust" plan --robust-debye-m 30,inf)
  charge_cli_test(plan_robust_columns 0 "worst_debye_m,r_min_worst_m,extra_J1_uC2,extra_J2_uC2" plan --robust-debye-m 30,300)
  charge_cli_test(plan_robust_none 4 "no robust schedule" plan --robust-debye-m 0.3,inf --out plan.csv)
  charge_cli_test(plan_robust_reversed 2 "L1 must be >= L0" plan --robust-debye-m 30,10 --out plan.csv)
  charge_cli_test(plan_robust_nan 2 "'nan' is not a number" plan --robust-debye-m nan,10 --out plan.csv)
  charge_cli_test(plan_robust_one_length 2 "two lengths" plan --robust-debye-m 30 --out plan.csv)
  charge_cli_test(rs_not_below_ro 2 "must be < r_o" plan --r-s-m 15 --out plan.csv)
  # Valid input without a schedule: exit 4 (not 2: the input is valid).
  charge_cli_test(mu_too_small 4 "below the minimum |mu_I,c| = 0.00214285" plan --mu-I-m3ps2 -0.001 --out plan.csv)
  charge_cli_test(receding 4 "never reaches r_o" plan --v2-mps -0.02,0,0 --out plan.csv)
  charge_cli_test(no_threat 4 "no collision to avoid" plan --r2-m -16,7.5,0 --out plan.csv)
  charge_cli_test(negative_mass 2 "--m1-kg" plan --m1-kg -5 --out plan.csv)
  charge_cli_test(negative_debye 2 "--debye-m" plan --debye-m -50 --out plan.csv)
  charge_cli_test(nan_state 2 "--r2-m" plan --r2-m nan,3,0 --out plan.csv)
  # Finite but overflowing states are bad input, never a nan in a no-solution message.
  charge_cli_test(position_overflows 2 "too large: its squares overflow" plan --r2-m 1e308,0,0 --out plan.csv)
  charge_cli_test(velocity_overflows 2 "too large: its squares overflow" plan --v2-mps 1e308,0,0 --out plan.csv)
  charge_cli_test(vector_empty_field 2 "'-16,,3,0' has 4 fields" plan --r2-m -16,,3,0 --out plan.csv)
  charge_cli_test(vector_trailing_comma 2 "field 3 is empty" plan --r2-m -16,3, --out plan.csv)
  charge_cli_test(points_fraction 2 "'2.5' is not a whole number" sweep --points 2.5 --out sweep.csv)
  charge_cli_test(compensate_without_debye 2 "needs --debye-m" plan --compensate-debye --out plan.csv)
  charge_cli_test(optimize_and_mu 2 "excludes" plan --optimize j1 --mu-I-m3ps2 -0.01 --out plan.csv)
  charge_cli_test(sweep_bad_gamma 2 "gamma = 0.5" sweep --gamma 0.5 --out sweep.csv)
  charge_cli_test(sweep_d_beyond_threat 2 "--to = 6 is invalid" sweep --kind d --to 6 --out sweep.csv)
  charge_cli_test(sweep_mu_below_minimum 2 "below the minimum" sweep --from 1e-6 --out sweep.csv)
  # cavoid-charge: rows refused up front beyond the documented limit.
  charge_cli_test(simulate_row_limit 2 "--sample-s 1e-09 implies 370487578037" simulate --sample-s 1e-9 --out sim.csv)
  charge_cli_test(sweep_d_row_limit 2 "above the limit of 1e+07 rows" sweep --kind d --points 1000000 --out sweep.csv)
  # Class 4: no schedule is exit 4 with the paper's condition; sweeps carry a status column.
  charge_cli_test(sweep_status_column 0 "Q_II_abs_gt_Q_I,status" sweep --kind d --points 2)
  charge_cli_test(sweep_mu_status_column 0 "J2_uC2,status" sweep --points 2)
  charge_cli_test(sweep_beyond_range 2 "must be at most 1e+05 |mu_I,c|" sweep --from 1e300 --to 1e301 --out sweep.csv)
  charge_cli_test(compensation_screened 4 "screens the Coulomb force" plan --debye-m 1e-17 --compensate-debye --out plan.csv)
  charge_cli_test(help_statuses 0 "4 valid input with no solution" --help)
  # Class 3: the t_B search converges where a fixed 1e-10 m tolerance did not.
  charge_cli_test(plan_mu_minus_100 0 ",-100,0.00017143" plan --mu-I-m3ps2=-100)
  charge_cli_test(sweep_d_issue_case 0 "14.985,periapsis" sweep --kind d --r-s-m 15 --r-o-m 20 --r2-m 50,1,0 --points 10)
  # Class 5: physically sensible ranges instead of nan/inf with exit 0.
  charge_cli_test(huge_masses 2 "'1e300' is not in the range" plan --m1-kg 1e300 --m2-kg 1e300 --out plan.csv)
  charge_cli_test(tiny_coulomb_constant 2 "'1e-298' is not in the range" plan --coulomb-constant 1e-298 --out plan.csv)
  # Class 7: N points, N rows: both ends, and the 1.0 x Q_I,c row of --kind d.
  charge_cli_test(sweep_two_points_first 0 "\n0.01,27.80867" sweep --from 0.01 --to 0.02 --points 2)
  charge_cli_test(sweep_two_points_last 0 "\n0.02,55.61735" sweep --from 0.01 --to 0.02 --points 2)
  charge_cli_test(sweep_d_unit_multiple 0 "2,circular,7.8837597330367055,-2.0022246941045614,0,ok\n2,periapsis,7.8837597330367055,-2.0022246941045614,0,ok" sweep --kind d --points 2 --from 1 --to 2)
  # Class 8: a head-on approach is named as such (exit 4), not "rectilinear motion" (exit 2).
  charge_cli_test(head_on 4 "head-on approach" plan --r2-m -16,0,0 --out plan.csv)
  charge_cli_test(numerical_breakdown_not_bad_input 1 "numerical breakdown" plan --r2-m -16,1e-9,0 --out plan.csv)
  # Class 9: options that do not apply are refused, not ignored.
  charge_cli_test(mu_with_circular 2 "does not apply to --branch circular" plan --branch circular --mu-I-m3ps2 5 --out plan.csv)
  charge_cli_test(sphere_larger_than_rs 2 "would touch at the safety distance" plan --sphere-radius-m 100 --out plan.csv)
  # Fails after the ideal row is ready: nothing may reach standard output or a file.
  charge_cli_test(compensation_fails_stdout 1 "did not converge" plan --debye-m 0.5 --compensate-debye --out -)
  charge_cli_test(compensation_fails_file 1 "did not converge" plan --debye-m 0.5 --compensate-debye --out plan.csv)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cli/reliability_cli_tests.cmake)
endif()

# ---- README's library example is the one the install test compiles -----------------
add_test(NAME docs.readme_example_in_sync
  COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DEXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/readme_example.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_readme_example.cmake)

# ---- docs/cli.md's --help blocks and the shell examples of README.md and docs/cli.md ------
# scripts/update-cli-docs.py --check compares each verbatim --help block with the built CLI's
# --help (and wants a block for every subcommand); run the script without --check to
# regenerate them. run_shell_examples.py runs every build/apps/ line of the sh blocks from the
# repository root, outputs in a temporary directory. Each has a fixture it must reject.
if(CAVOID_BUILD_APPS)
  find_package(Python3 COMPONENTS Interpreter)
  set(cli_exes --exe cavoid-sweep=$<TARGET_FILE:cavoid-sweep> --exe cavoid-charge=$<TARGET_FILE:cavoid-charge>
               --exe cavoid-cdm=$<TARGET_FILE:cavoid-cdm>)
  # The README's first command (scripts/run-main.sh) on the programs of this build: its summary
  # is composed by awk from the CSVs' headers, which no other test reads.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/run_main)
  add_test(NAME scripts.run_main
    COMMAND ${CMAKE_COMMAND} -E env BUILD_DIR=${CMAKE_BINARY_DIR} CAVOID_MAIN_NO_BUILD=1
            bash ${PROJECT_SOURCE_DIR}/scripts/run-main.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/run_main)
  set_tests_properties(scripts.run_main PROPERTIES
    PASS_REGULAR_EXPRESSION "Summary: objects 000038771 and 000030802 .* leaves Pc = 9[.]99[0-9]e-05, as verified by propagating both objects .*wrote cavoid-sweep[.]csv")
  set(docs_tests docs.cli_help_in_sync docs.cli_help_check_rejects_stale docs.shell_examples
                 docs.shell_examples_reject_failure)
  if(Python3_Interpreter_FOUND)
    set(update_cli_docs ${PROJECT_SOURCE_DIR}/scripts/update-cli-docs.py)
    set(shell_examples ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_shell_examples.py)
    add_test(NAME docs.cli_help_in_sync COMMAND Python3::Interpreter ${update_cli_docs} --check ${cli_exes})
    add_test(NAME docs.cli_help_check_rejects_stale
      COMMAND Python3::Interpreter ${update_cli_docs} --check --no-coverage ${cli_exes}
              --doc ${CMAKE_CURRENT_SOURCE_DIR}/docs/stale_cli.md)
    set_tests_properties(docs.cli_help_check_rejects_stale PROPERTIES
      PASS_REGULAR_EXPRESSION "an option that cavoid-cdm pc does not have.*Regenerate them with: python3 scripts/update-cli-docs.py")
    add_test(NAME docs.shell_examples
      COMMAND Python3::Interpreter ${shell_examples} --root ${PROJECT_SOURCE_DIR}
              --tmp ${CMAKE_CURRENT_BINARY_DIR}/docs/shell_examples ${cli_exes} README.md docs/cli.md)
    add_test(NAME docs.shell_examples_reject_failure
      COMMAND Python3::Interpreter ${shell_examples} --root ${PROJECT_SOURCE_DIR}
              --tmp ${CMAKE_CURRENT_BINARY_DIR}/docs/shell_examples_reject ${cli_exes} tests/docs/broken_example.md)
    set_tests_properties(docs.shell_examples_reject_failure PROPERTIES
      PASS_REGULAR_EXPRESSION "no-such-file.cdm --out pc.csv` exited 2")
  else()
    # Not skipped: without python3 these checks fail, saying what is missing.
    foreach(t IN LISTS docs_tests)
      add_test(NAME ${t} COMMAND ${CMAKE_COMMAND} "-DMESSAGE=${t} needs python3 (scripts/install-deps.sh installs it)"
                                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/fail.cmake)
    endforeach()
  endif()
endif()

# ---- The installed package works for a consumer project -------------------------
# Skipped under sanitizers: the consumer is built without them and cannot link an
# instrumented static libcavoid.
if(CAVOID_INSTALL AND NOT CAVOID_SANITIZE)
  add_test(NAME install.consumer_project
    COMMAND ${CMAKE_COMMAND} -DCAVOID_BUILD_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -DGENERATOR=${CMAKE_GENERATOR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
endif()
