# Reliability CLI tests (bad values, limits, no partial output), included from tests/CMakeLists.txt inside its
# CLI section (cdm_cli_test, charge_cli_test and ${cdm_real} are defined there).

set(cdm_cara_20580 ${CAVOID_CDM_DATA_DIR}/cara-pc/000020580_conj_000002017_20230613_001923_20230608_063715.cdm)
set(cdm_cara_30580 ${CAVOID_CDM_DATA_DIR}/cara-pc/000030580_conj_000019175_20230302_224136_20230224_154111.cdm)

# The CSV on standard output is checked: rows as wide as the header, no nan or inf anywhere.
function(reliability_csv_test exe name expect_exit expect_text)
  add_test(NAME cli.${exe}.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${exe}/${name}
            -DEXPECT_EXIT=${expect_exit} "-DEXPECT_TEXT=${expect_text}" "-DNONEMPTY=" "-DARGS=${ARGN}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_csv.cmake)
endfunction()

# Class 1: HBR >> sigma gave Pc = 0.5 (GK missed the peak) or 1.0000000000000004; the truth is 1.
cdm_cli_test(pc_hbr_1e6_is_one 0 ",1e+06,1,true,0," pc ${cdm_cara_20580} --hbr-m 1e6)
# Class 3: Pc below the smallest double is 0 with log10_pc (was exit 1).
cdm_cli_test(pc_hbr_1e-200_underflows 0 ",1e-200,0,false,-406.7" pc ${cdm_cara_20580} --hbr-m 1e-200)
# Class 6: special files refused from their type, without reading or blocking.
cdm_cli_test(pc_dev_zero 1 "not a regular file" pc /dev/zero --out pc.csv)
# Class 4: the CW model refused for an eccentric manoeuvring object (e = 0.84), allowed for the other.
cdm_cli_test(plan_eccentric_refused 2 "manoeuvring object 1 of" plan ${cdm_cara_30580} --dynamics cw --hbr-m 10 --from-h 6 --to-h 6 --out plan.csv)
# The exact models hold at any e < 1: the same conjunction is planned with the default (j2).
cdm_cli_test(plan_eccentric_j2 0 "" plan ${cdm_cara_30580} --hbr-m 10 --from-h 6 --to-h 6 --out plan.csv)
# A number where a FILE is expected: an option value in the wrong place.
cdm_cli_test(misplaced_option_value 2 "no file '1e-5': it is a number" plan ${cdm_real} --max-pc 1e-4 1e-5)
cdm_cli_test(pc_misplaced_option_value 2 "no file '1e-5': it is a number" pc ${cdm_real} 1e-5)
cdm_cli_test(plan_min_miss_beyond_linear 2 "--min-miss-m" plan ${cdm_real} --min-miss-m 1e300 --from-h 6 --to-h 6 --out plan.csv)
cdm_cli_test(plan_from_h_beyond_j2_window 2 "--from-h 1000: --dynamics j2 plans burns at most 720 h" plan ${cdm_real} --from-h 1000 --to-h 1000 --out plan.csv)
cdm_cli_test(plan_eccentric_other_object 0 "t_before_tca_s" plan ${cdm_cara_30580} --hbr-m 10 --from-h 6 --to-h 6 --manoeuvring-object 2)

# Class 7: a log Debye sweep over the whole double range wrote debye_m = inf.
reliability_csv_test(cavoid-charge debye_sweep_whole_range 0 "debye_m" sweep --kind debye --log --from 1e-30 --to 1.7e308 --points 3)
# Class 10: a nearly head-on approach planned (was exit 1, "t_B search did not converge ... nan m").
charge_cli_test(plan_head_on_j2 0 "t_A_s" plan --r2-m=-16,0.001,0 --optimize=j2)
# Class 10: --integrator without a flight is an error, not silently ignored.
charge_cli_test(plan_integrator_without_debye 2 "--integrator cvode applies" plan --integrator cvode)
charge_cli_test(plan_integrator_with_debye 0 "t_A_s" plan --integrator cvode --debye-m 50)

# Class 9: --out naming an input (itself, a symlink, a hard link) is refused before any work.
function(out_is_input_test name)
  add_test(NAME cli.cavoid-cdm.out_is_input.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cavoid-cdm> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/cavoid-cdm/out_is_input.${name}
            -DINPUT=${cdm_real} -DEXPECT_EXIT=2 "-DEXPECT_TEXT=is the input" "-DARGS=${ARGN}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_out_is_input.cmake)
endfunction()
out_is_input_test(pc_same pc in.cdm --out in.cdm)
out_is_input_test(pc_symlink pc in.cdm --out link.cdm)
out_is_input_test(plan_hard_link plan in.cdm --from-h 6 --to-h 6 --out hard.cdm)
out_is_input_test(plan_several_second plan ${cdm_real} in.cdm --from-h 6 --to-h 6 --out link.cdm)
out_is_input_test(tradespace_same tradespace in.cdm --out in.cdm)

# Class 8: the tradespace row limit up front, a bad --out before the work.
cdm_cli_test(tradespace_rows_times_points 2 "more than the limit of 10000000 rows" tradespace ${cdm_real} --from-h 24 --to-h 1 --step-s 1 --dv-points 100000 --out t.csv)
cdm_cli_test(tradespace_bad_out_first 1 "cannot open" tradespace ${cdm_real} --out /nonexistent-dir/t.csv)

# Class 7: limits of the model, never inf or nan.
cdm_cli_test(plan_from_h_phase 2 "--from-h 1e+300" plan ${cdm_real} --from-h 1e300 --to-h 1e300 --out plan.csv)
# Exit 3 (a failed row, its cells empty, the CSV complete) instead of 1.5e145 m/s or 6.2e6 m/s "ok".
reliability_csv_test(cavoid-cdm plan_to_h_tiny 3 "escape margin" plan ${cdm_real} --from-h 1e-9 --to-h 1e-9)
cdm_cli_test(plan_return_phase 2 "orbit phase" plan ${cdm_real} --from-h 6 --to-h 6 --restitution-after-h 1e9 --restitution-within-h 1 --out plan.csv)
reliability_csv_test(cavoid-cdm plan_hbr_beyond_escape_csv_finite 3 "escape margin" plan ${cdm_cara_20580} --hbr-m 1e150 --from-h 6 --to-h 6)
# The same limit for one burn over several conjunctions (it planned 1.5e145 m/s "ok").
reliability_csv_test(cavoid-cdm plan_several_hbr_beyond_escape 3 "escape margin" plan ${cdm_real} ${cdm_several}/second_secondary.cdm --hbr-m 1e150 --from-h 6 --to-h 6)
# cavoid-charge sweep names its options, not the library's parameters (mu_min_abs, d_max_m).
charge_cli_test(sweep_mu_from_named 2 "--from = 0.001 is invalid" sweep --kind mu-I --from 0.001 --to 1 --points 3)
charge_cli_test(sweep_d_order_named 2 "must be <= --to" sweep --kind d --from 100 --to 1 --points 3)
