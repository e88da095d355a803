mlf_add_test(test_tfm_unit SOURCES test_tfm_unit.cpp DEPENDS mlf::tfm LABELS unit)
mlf_add_test(test_tfm_validation SOURCES test_tfm_validation.cpp DEPENDS mlf::tfm LABELS validation TIMEOUT 300)
