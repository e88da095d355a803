#pragma once
// `mlf bench lbm`: the machine's in-place memory bandwidth and the solver's MLUPS, measured in the
// same process. The bandwidth kernel reads and writes every double of a large array once per pass
// (the traffic of an in-place LBM update, no write-allocate surprise); the roofline of the D3Q19
// AA-pattern kernel is bandwidth / 304 B per lattice update (19 doubles read + 19 written).
// porous_ratio: MLUPS per fluid cell of a random phi = 0.3 array (d = 24) over the empty box's,
// at the same thread count, their timed blocks interleaved in the same run.
#include <nlohmann/json.hpp>

namespace mlf::lbm {

struct BenchSettings {
    int box = 128;               // empty periodic box, cells per side
    int random_box = 128;        // phi = 0.3 random array box
    double random_d = 24;        // its sphere diameter in cells
    long steps = 20;             // timed steps per measurement
    long bandwidth_doubles = 1L << 25;  // 256 MB
};

nlohmann::json run_lbm_benchmark(const BenchSettings& settings);

}  // namespace mlf::lbm
