mlf_add_test(test_piv SOURCES test_piv.cpp DEPENDS mlf::piv LABELS unit)
# PIV/DIA of a real (small) DPM run against the DPM's own front-layer averages.
mlf_add_test(test_piv_dpm SOURCES test_piv_dpm.cpp DEPENDS mlf::piv mlf::dpm LABELS validation TIMEOUT 120)
# A run folder without particle snapshots: exit 2 naming particles.h5, nothing written.
add_test(NAME piv_without_snapshots_exits_2
         COMMAND sh -c "rm -rf \"$2\" && mkdir -p \"$2\" && out=$(\"$1\" piv \"$2\" --no-plot 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q 'particles.h5' && test ! -e \"$2/piv\"" sh
                 $<TARGET_FILE:mlf> ${CMAKE_CURRENT_BINARY_DIR}/empty_run
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(piv_without_snapshots_exits_2 PROPERTIES LABELS unit TIMEOUT 60)
