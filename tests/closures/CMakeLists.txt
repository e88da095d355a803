mlf_add_test(test_drag_laws SOURCES test_drag_laws.cpp DEPENDS mlf::closures LABELS unit)
