mlf_add_test(test_drag_table SOURCES test_drag_table.cpp DEPENDS mlf::fitting LABELS unit)
mlf_add_test(test_drag_fit SOURCES test_drag_fit.cpp DEPENDS mlf::fitting LABELS validation TIMEOUT 60)
mlf_add_test(test_fit_cli SOURCES test_fit_cli.cpp DEPENDS nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_fit_cli mlf)
