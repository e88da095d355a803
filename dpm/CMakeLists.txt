mlf_add_module(dpm
  SOURCES
    particles.cpp
    contact_model.cpp
    neighbor_list.cpp
    dem_system.cpp
    periodic_dem.cpp
    granular_scenes.cpp
  DEPENDS
    mlf::core mlf::closures OpenMP::OpenMP_CXX)
