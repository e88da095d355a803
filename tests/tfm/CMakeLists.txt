mlf_add_test(test_tfm_unit SOURCES test_tfm_unit.cpp DEPENDS mlf::tfm LABELS unit)
mlf_add_test(test_dpm_initial_state SOURCES test_dpm_initial_state.cpp DEPENDS mlf::tfm LABELS unit)
mlf_add_test(test_tfm_validation SOURCES test_tfm_validation.cpp DEPENDS mlf::tfm LABELS validation TIMEOUT 300)
mlf_add_cli_test(tfm_check_single_bubble COMMAND check cases/tfm_single_bubble.toml LABELS unit)
mlf_add_cli_test(tfm_check_kuipers_jet COMMAND check cases/tfm_kuipers_jet.toml LABELS unit)
mlf_add_cli_test(tfm_check_bubbling_bed COMMAND check cases/tfm_bubbling_bed.toml LABELS unit)
mlf_add_cli_test(tfm_bench_json COMMAND bench tfm --json --time 0.005 LABELS unit PASS_REGEX "\"cell_steps_per_s\":[0-9]")
mlf_add_cli_test(tfm_check_openfoam_twin COMMAND check cases/tfm_openfoam_fluidised_bed.toml LABELS unit)
# A run that detects its own failure (overpacking without frictional pressure) exits with status 3.
add_test(NAME tfm_run_overpacking_exits_3
         COMMAND sh -c "\"$1\" run tests/tfm/overpacking_case.toml --out \"$2\"; test $? -eq 3" sh
                 $<TARGET_FILE:mlf> ${CMAKE_CURRENT_BINARY_DIR}/overpacking_run
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(tfm_run_overpacking_exits_3 PROPERTIES LABELS unit TIMEOUT 60)
# The scenes where the step controller used to collapse and the pressure drop turned negative.
mlf_add_test(test_tfm_robustness SOURCES test_tfm_robustness.cpp DEPENDS mlf::tfm LABELS validation TIMEOUT 120)
mlf_add_test(test_tfm_robustness_long SOURCES test_tfm_robustness_long.cpp DEPENDS mlf::tfm LABELS long TIMEOUT 1200)
