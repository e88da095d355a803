mlf_add_module(lbm
  SOURCES
    benchmark.cpp
    boundary.cpp
    campaign.cpp
    collision.cpp
    drag_point.cpp
    lattice_solver.cpp
    sphere_array.cpp
    voxel_geometry.cpp
  DEPENDS
    mlf::core GSL::gsl OpenMP::OpenMP_CXX)
