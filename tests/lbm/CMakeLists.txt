mlf_add_test(lbm_unit_tests
  SOURCES test_lattice.cpp test_sphere_array.cpp test_sizing.cpp
  DEPENDS mlf::lbm
  LABELS unit)
mlf_add_test(lbm_validation_tests
  SOURCES test_drag_validation.cpp
  DEPENDS mlf::lbm
  LABELS validation
  TIMEOUT 600)
