#include "piv/frames.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"

namespace mlf::piv {

RunFrames::RunFrames(const std::filesystem::path& run_dir) : particles_(run_dir / "particles.h5") {
    if (!std::filesystem::is_directory(run_dir))
        throw InputError(fmt::format("piv: the run folder {} does not exist", run_dir.string()));
    if (!std::filesystem::exists(particles_))
        throw InputError(fmt::format("piv: {} has no particle snapshots (particles.h5 is missing; run the case with "
                                     "[dpm.output] snapshot_interval > 0, the camera's frame period)",
                                     run_dir.string()));
    const std::filesystem::path fields = run_dir / "fields.h5";
    if (!std::filesystem::exists(fields))
        throw InputError(fmt::format("piv: {} has no fields.h5 (its /grid gives the box of the bed)", run_dir.string()));
    {
        const Hdf5File g = Hdf5File::open_read(fields);
        const char* axes[3] = {"/grid/x", "/grid/y", "/grid/z"};
        for (int a = 0; a < 3; ++a) {
            const auto nodes = g.read_reals(axes[a]).values;
            if (nodes.size() < 2) throw InputError(fmt::format("piv: {}:{} has fewer than two nodes", fields.string(), axes[a]));
            box_.lo[a] = nodes.front(), box_.hi[a] = nodes.back();
        }
    }
    const Hdf5File f = Hdf5File::open_read(particles_);
    for (const std::string& s : f.list("/"))
        if (s.rfind("step_", 0) == 0) steps_.push_back(s);
    std::sort(steps_.begin(), steps_.end());
    for (const std::string& s : steps_) times_.push_back(f.real_attribute("/" + s, "time"));
    if (steps_.size() < 2)
        throw InputError(fmt::format("piv: {} holds {} particle snapshot(s); a PIV pair needs two consecutive frames",
                                     particles_.string(), steps_.size()));
    for (std::size_t k = 1; k < times_.size(); ++k)
        if (!(times_[k] > times_[k - 1]))
            throw InputError(fmt::format("piv: {}: the snapshot times are not increasing at /{} (t = {} s)",
                                         particles_.string(), steps_[k], times_[k]));
    const auto r = f.read_reals("/" + steps_.front() + "/r").values;
    for (double ri : r) max_diameter_ = std::max(max_diameter_, 2.0 * ri);
}

ParticleFrame RunFrames::frame(std::size_t k) const {
    const Hdf5File f = Hdf5File::open_read(particles_);
    const std::string g = "/" + steps_.at(k);
    ParticleFrame p;
    p.time = times_[k];
    p.x = f.read_reals(g + "/x").values;
    p.v = f.read_reals(g + "/v").values;
    p.r = f.read_reals(g + "/r").values;
    p.id = f.read_integers(g + "/id").values;
    if (p.x.size() != 3 * p.r.size() || p.v.size() != p.x.size() || p.id.size() != p.r.size())
        throw InputError(fmt::format("piv: {}:{} has datasets of inconsistent length", particles_.string(), g));
    return p;
}

}  // namespace mlf::piv
