mlf_add_test(test_drag_laws SOURCES test_drag_laws.cpp DEPENDS mlf::closures LABELS unit)
mlf_add_test(test_ktgf SOURCES test_ktgf.cpp test_ktgf_closure_file.cpp DEPENDS mlf::closures LABELS unit)
mlf_add_test(test_fitted_drag SOURCES test_fitted_drag.cpp DEPENDS mlf::closures Ceres::ceres LABELS unit)
mlf_add_test(test_drag_span SOURCES test_drag_span.cpp DEPENDS mlf::closures LABELS unit)
