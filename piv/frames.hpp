#pragma once
// The camera's view of a DPM run folder: the particle snapshots of particles.h5 (one per camera
// frame, docs/file_formats.md) and the bed's box from the node coordinates of fields.h5. Nothing
// else of the DPM is used, so PIV/DIA measure a simulated bed the way a camera measures a real
// one. The camera looks at the front wall y = 0 along +y; the image plane is x (horizontal) by z
// (vertical).
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mlf::piv {

// The box of the bed [m]: x, y (depth, the front wall at y_min) and z (height) ranges.
struct Box {
    std::array<double, 3> lo{}, hi{};
    double depth() const { return hi[1] - lo[1]; }
};

// One particle snapshot: positions and velocities (N×3), radii, identities.
struct ParticleFrame {
    double time = 0.0;
    std::vector<double> x, v, r;
    std::vector<std::int64_t> id;
    std::size_t size() const { return r.size(); }
};

class RunFrames {
public:
    // Opens RUN_DIR/particles.h5 and RUN_DIR/fields.h5. InputError naming the missing file or
    // saying that the run holds fewer than two snapshots (no frame pair).
    explicit RunFrames(const std::filesystem::path& run_dir);

    const Box& box() const { return box_; }
    std::size_t size() const { return steps_.size(); }
    double time(std::size_t k) const { return times_[k]; }
    ParticleFrame frame(std::size_t k) const;
    // The largest particle diameter of the first snapshot [m].
    double max_diameter() const { return max_diameter_; }
    const std::filesystem::path& particles_file() const { return particles_; }

private:
    std::filesystem::path particles_;
    std::vector<std::string> steps_;
    std::vector<double> times_;
    Box box_;
    double max_diameter_ = 0.0;
};

}  // namespace mlf::piv
