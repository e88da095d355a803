mlf_add_module(lbm
  SOURCES
    boundary.cpp
    collision.cpp
    drag_point.cpp
    lattice_solver.cpp
    sphere_array.cpp
    voxel_geometry.cpp
  DEPENDS
    mlf::core GSL::gsl OpenMP::OpenMP_CXX)
