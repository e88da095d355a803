#include "dpm/drag_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"

namespace mlf::dpm {

int DragCoverage::phi_bin(double phi) {
    if (!(phi > 0.0)) return 0;
    return std::clamp(static_cast<int>(std::floor(phi / kPhiWidth + 1e-9)), 0, kPhiBins - 1);
}

int DragCoverage::re_bin(double re) {
    if (!(re > 0.0)) return 0;
    return std::clamp(static_cast<int>(std::floor((std::log10(re) - kLogReMin) / kLogReWidth + 1e-9)), 0, kReBins - 1);
}

void DragCoverage::add(double phi, double re, double impulse, bool covered) {
    if (!(impulse > 0.0) || !std::isfinite(impulse)) return;
    const int k = phi_bin(phi) * kReBins + re_bin(re);
    bins_[k] += impulse;
    total_ += impulse;
    if (covered) covered_bins_[k] += impulse, covered_ += impulse;
}

void DragCoverage::add_step(const DragLaw& law, const std::vector<double>& phi, const std::vector<double>& re,
                            const std::vector<double>& drag, double dt) {
    const std::size_t n = std::min({phi.size(), re.size(), drag.size()});
    for (std::size_t i = 0; i < n; ++i) add(phi[i], re[i], drag[i] * dt, !law.extrapolated(phi[i], re[i]));
}

double DragCoverage::fraction() const {
    return total_ > 0.0 ? covered_ / total_ : std::numeric_limits<double>::quiet_NaN();
}

CsvTable DragCoverage::table() const {
    CsvTable t;
    t.columns = {"phi_lo", "phi_hi", "log10re_lo", "log10re_hi", "impulse", "covered_impulse"};
    for (int i = 0; i < kPhiBins; ++i)
        for (int j = 0; j < kReBins; ++j)
            t.add_row({i * kPhiWidth, (i + 1) * kPhiWidth, kLogReMin + j * kLogReWidth, kLogReMin + (j + 1) * kLogReWidth,
                       bins_[i * kReBins + j], covered_bins_[i * kReBins + j]});
    return t;
}

CsvTable DragCoverage::region_table(const DragLaw& law) {
    CsvTable t;
    t.columns = {"kind", "phi", "re", "log10re"};
    const auto& s = law.span();
    const auto num = [](double x) { return fmt::format("{:.10g}", x); };
    for (std::size_t i = 0; i < s.points_phi().size(); ++i)
        t.rows.push_back({"point", num(s.points_phi()[i]), num(s.points_re()[i]),
                          num(drag::DragSpan::log10_re(s.points_re()[i]))});
    for (const auto& v : s.vertices()) t.rows.push_back({"vertex", num(v[0]), num(std::pow(10.0, v[1])), num(v[1])});
    return t;
}

void DragCoverage::save(Hdf5File& f, const std::string& group) const {
    f.write(group + "/bins", std::span<const double>(bins_), Shape{std::size_t{kPhiBins}, std::size_t{kReBins}}, "N s");
    f.write(group + "/covered_bins", std::span<const double>(covered_bins_),
            Shape{std::size_t{kPhiBins}, std::size_t{kReBins}}, "N s");
    const std::vector<double> sums = {total_, covered_};
    f.write(group + "/sums", std::span<const double>(sums), Shape{2}, "N s");
}

void DragCoverage::load(const Hdf5File& f, const std::string& group) {
    if (!f.exists(group + "/bins")) return;  // a checkpoint written without the coverage: start from zero
    auto b = f.read_reals(group + "/bins").values, c = f.read_reals(group + "/covered_bins").values;
    const auto s = f.read_reals(group + "/sums").values;
    if (b.size() != bins_.size() || c.size() != bins_.size() || s.size() != 2)
        throw InputError(fmt::format("checkpoint: {} has {} bins, expected {}", group, b.size(), bins_.size()));
    bins_ = std::move(b), covered_bins_ = std::move(c);
    total_ = s[0], covered_ = s[1];
}

}  // namespace mlf::dpm
