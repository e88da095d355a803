mlf_add_module(tfm
  SOURCES
    tfm_solver.cpp
    tfm_fields.cpp
    tfm_momentum.cpp
    tfm_pressure.cpp
    tfm_solids.cpp
    tfm_theta.cpp
    cell_system.cpp
    dpm_initial_state.cpp
    tfm_scene.cpp
  DEPENDS
    mlf::core mlf::closures)
