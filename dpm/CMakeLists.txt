mlf_add_module(dpm
  SOURCES
    particles.cpp
    contact_model.cpp
    neighbor_list.cpp
    dem_system.cpp
    bed_builder.cpp
    gas_phase.cpp
    coupling.cpp
    cfd_dem.cpp
    benchmark.cpp
    statistics.cpp
    periodic_dem.cpp
    granular_scenes.cpp
    granular_campaign.cpp
  DEPENDS
    mlf::core mlf::closures OpenMP::OpenMP_CXX)
