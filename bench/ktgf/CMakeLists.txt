# The μ sweep of docs/validation/ktgf.md (workflows/ktgf_friction_sweep.hpp).
add_executable(ktgf_friction_sweep ktgf_friction_sweep.cpp)
target_link_libraries(ktgf_friction_sweep PRIVATE mlf::workflows)
