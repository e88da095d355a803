mlf_add_module(fitting
  SOURCES
    drag_table.cpp
    drag_fit.cpp
    fit_stage.cpp
    ktgf_fit.cpp
  DEPENDS
    mlf::core mlf::closures Ceres::ceres muparser::muparser mlf_hdf5 Eigen3::Eigen)
