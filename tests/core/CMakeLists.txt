mlf_add_test(test_case_file SOURCES test_case_file.cpp DEPENDS mlf::core LABELS unit)
