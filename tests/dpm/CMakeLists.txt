# core/grid is owned by the dpm helper and tested here until tests/core/grid/ has its own hook.
mlf_add_test(test_core_grid SOURCES test_core_grid.cpp DEPENDS mlf::core LABELS unit)
mlf_add_test(test_contact_model SOURCES test_contact_model.cpp DEPENDS mlf::dpm LABELS unit)
mlf_add_test(test_contacts SOURCES test_contacts.cpp DEPENDS mlf::dpm LABELS validation TIMEOUT 60)
mlf_add_test(test_coupling SOURCES test_coupling.cpp DEPENDS mlf::dpm LABELS validation TIMEOUT 60)
mlf_add_test(test_granular_scenes SOURCES test_granular_scenes.cpp DEPENDS mlf::dpm LABELS validation TIMEOUT 120)
mlf_add_test(test_packed_bed SOURCES test_packed_bed.cpp DEPENDS mlf::dpm LABELS validation TIMEOUT 120)
mlf_add_test(test_statistics SOURCES test_statistics.cpp DEPENDS mlf::dpm LABELS unit)
mlf_add_test(test_dpm_scene SOURCES test_dpm_scene.cpp DEPENDS mlf::dpm LABELS validation TIMEOUT 60)
mlf_add_test(test_drag_coverage SOURCES test_drag_coverage.cpp DEPENDS mlf::dpm LABELS validation TIMEOUT 60)
# Every [dpm] scene of cases/ passes the strict schema and the cross-key checks.
foreach(scene packed_bed single_bubble single_bubble_koch_hill bubbling_bed bubbling_bed_reduced bubbling_bed_reduced_2ms)
  mlf_add_cli_test(dpm_check_${scene} COMMAND check cases/dpm_${scene}.toml LABELS unit)
endforeach()
add_test(NAME dpm_run_bad_jet_exits_2
         COMMAND sh -c "\"$1\" run tests/dpm/bad_jet_case.toml --out \"$2\"; test $? -eq 2 && test ! -e \"$2/series.csv\"" sh
                 $<TARGET_FILE:mlf> ${CMAKE_CURRENT_BINARY_DIR}/bad_jet_run
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(dpm_run_bad_jet_exits_2 PROPERTIES LABELS unit TIMEOUT 60)
