#pragma once
// Where a CFD-DEM run's drag comes from, and how much of it the drag law was built for.
//
// Every gas step, each particle adds its drag impulse |F_drag,i| Δt_gas (the drag of
// dpm/coupling.hpp, without the pressure-gradient force, held over the DEM sub-steps) at the
// (φ_i, Re_i) the drag law was evaluated with: φ_i the solid fraction at the particle and
// Re_i = ρ_g d (1−φ_i)|u_i − v_i|/μ_g (superficial slip, the closure interface of
// closures/drag_law.hpp; docs/fitting.md). The impulse is binned in (φ, log10 Re) and
//   coverage = Σ impulse where the law is not extrapolated / Σ impulse,
// "not extrapolated" being DragLaw::extrapolated: inside the table's hull for a fitted law, inside
// the declared validity box for a named one (closures/drag/drag_span.hpp). The fraction is summed
// per particle-step, not from the bins, so it does not depend on the binning.
//
// Bins: φ in [0, 0.75) by 0.025 (the porosity floor keeps φ ≤ 0.75), log10 Re in [−3, 4) by 0.25;
// a value on a bin edge (to 10⁻⁹ of a bin) belongs to the bin above; values outside go to the first or last bin (Re below 10⁻³, particles at rest, to the first).
#include <filesystem>
#include <string>
#include <vector>

#include "closures/drag_law.hpp"
#include "core/csv.hpp"

namespace mlf {
class Hdf5File;
}

namespace mlf::dpm {

class DragCoverage {
public:
    static constexpr int kPhiBins = 30, kReBins = 28;
    static constexpr double kPhiWidth = 0.025, kLogReMin = -3.0, kLogReWidth = 0.25;

    void add(double phi, double re, double impulse, bool covered);
    // Every particle of the last coupling step: φ_i, Re_i and |F_drag,i|, over one gas step dt.
    void add_step(const DragLaw& law, const std::vector<double>& phi, const std::vector<double>& re,
                  const std::vector<double>& drag, double dt);

    double total() const { return total_; }
    double covered() const { return covered_; }
    double fraction() const;  // covered/total; NaN before any drag
    double bin(int i_phi, int i_re) const { return bins_[i_phi * kReBins + i_re]; }
    static int phi_bin(double phi);
    static int re_bin(double re);

    // Columns phi_lo, phi_hi, log10re_lo, log10re_hi, impulse [N s], covered_impulse [N s].
    CsvTable table() const;
    // The region the law was built on: kind (point: a table point, vertex: a corner of the hull or
    // box, in order), phi, re, log10re.
    static CsvTable region_table(const DragLaw& law);

    void save(Hdf5File& f, const std::string& group) const;
    void load(const Hdf5File& f, const std::string& group);

private:
    std::vector<double> bins_ = std::vector<double>(kPhiBins * kReBins, 0.0);
    std::vector<double> covered_bins_ = std::vector<double>(kPhiBins * kReBins, 0.0);
    double total_ = 0.0, covered_ = 0.0;
};

}  // namespace mlf::dpm
