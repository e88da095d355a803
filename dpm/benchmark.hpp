#pragma once
// `mlf bench dpm`: particle-steps per second of (a) a settling bed of soft spheres without gas
// (the scene of bench/peers/liggghts/in.settle: 2.5 mm glass, k_n = 10⁴ N/m, e_n = 0.9, μ = 0.1,
// Δt = t_c/20, 80 × 80 mm box) and (b) the coupled pseudo-2D bubbling bed (Table 1 geometry,
// 150 × 15 mm, 10 mm gas cells, 1.3 m/s background), each at 1 and 2 OpenMP threads.
#include <nlohmann/json.hpp>

namespace mlf::dpm {

struct DpmBenchmarkOptions {
    long settling_particles = 20000;
    long settling_steps = 2000;
    long bubbling_particles = 8000;
    long bubbling_gas_steps = 40;
    int max_threads = 2;
};

nlohmann::json run_dpm_benchmark(const DpmBenchmarkOptions& options);

}  // namespace mlf::dpm
