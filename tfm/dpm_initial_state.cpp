#include "tfm/dpm_initial_state.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"

namespace mlf::tfm {

namespace {
// Overlap length of [a0, a1) and [b0, b1).
double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }
}  // namespace

DpmStart state_from_dpm(const TfmSettings& s, const std::filesystem::path& file, double theta_floor) {
    const auto& g = s.grid;
    const Hdf5File f = Hdf5File::open_read(file);
    const auto box = f.reals_attribute("/", "box_m");
    const auto cells_d = f.reals_attribute("/", "cells");
    if (box.size() != 3 || cells_d.size() != 3)
        throw InputError(fmt::format("{}: box_m and cells must hold three values (a DPM jet_state.h5)", file.string()));
    const int n[3] = {static_cast<int>(cells_d[0]), static_cast<int>(cells_d[1]), static_cast<int>(cells_d[2])};
    const double tfm_box[3] = {g.length(0), g.length(1), g.length(2)};
    for (int a = 0; a < 3; ++a)
        if (std::fabs(box[a] - tfm_box[a]) > 1e-9 * std::max(box[a], tfm_box[a]))
            throw InputError(fmt::format("{}: the DPM state is for a box of {:g} x {:g} x {:g} m, the TFM's is {:g} x {:g} x "
                                         "{:g} m ([tfm] width, depth, height)",
                                         file.string(), box[0], box[1], box[2], tfm_box[0], tfm_box[1], tfm_box[2]));
    for (int a : {0, 2})
        if (n[a] % g.n(a) != 0 && g.n(a) % n[a] != 0)
            throw InputError(fmt::format("{}: the DPM state is on a {} x {} x {} grid, the TFM's {} x {} (nx, nz) is not "
                                         "nested with it (one cell count must be a whole multiple of the other)",
                                         file.string(), n[0], n[1], n[2], g.n(0), g.n(2)));
    const std::size_t nd = static_cast<std::size_t>(n[0]) * n[1] * n[2];
    const auto eps = f.read_reals("/eps_s").values, us = f.read_reals("/u_s").values, th = f.read_reals("/theta").values;
    if (eps.size() != nd || th.size() != nd || us.size() != 3 * nd)
        throw InputError(fmt::format("{}: eps_s, u_s and theta must hold {} x {} x {} cells", file.string(), n[0], n[1], n[2]));
    // Averaged over y: solids volume, momentum and θ sums on the DPM's x–z cells.
    const int nxd = n[0], nzd = n[2];
    std::vector<double> e2(nxd * nzd, 0.0), ux(nxd * nzd, 0.0), uz(nxd * nzd, 0.0), t2(nxd * nzd, 0.0);
    for (int k = 0; k < nzd; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < nxd; ++i) {
                const std::size_t c = i + static_cast<std::size_t>(nxd) * (j + static_cast<std::size_t>(n[1]) * k);
                const int q = i + nxd * k;
                e2[q] += eps[c] / n[1];
                ux[q] += eps[c] * us[3 * c] / n[1], uz[q] += eps[c] * us[3 * c + 2] / n[1];
                t2[q] += eps[c] * th[c] / n[1];
            }
    const double hx = box[0] / nxd, hz = box[2] / nzd;
    grid::CellField eps_s(g, 0.0), theta(g, s.numerics.theta_initial);
    std::vector<double> mx(g.cell_count(), 0.0), mz(g.cell_count(), 0.0);
    for (int k = 0; k < g.n(2); ++k)
        for (int i = 0; i < g.n(0); ++i) {
            const double x0 = g.face_position(0, i) - g.origin(0), x1 = x0 + g.h(0);
            const double z0 = g.face_position(2, k) - g.origin(2), z1 = z0 + g.h(2);
            double e = 0, mxs = 0, mzs = 0, ts = 0;
            for (int kd = std::max(0, static_cast<int>(z0 / hz) - 1); kd < std::min(nzd, static_cast<int>(z1 / hz) + 1); ++kd)
                for (int id = std::max(0, static_cast<int>(x0 / hx) - 1); id < std::min(nxd, static_cast<int>(x1 / hx) + 1); ++id) {
                    const double w = overlap(x0, x1, id * hx, (id + 1) * hx) * overlap(z0, z1, kd * hz, (kd + 1) * hz) /
                                     (g.h(0) * g.h(2));
                    if (w <= 0) continue;
                    const int q = id + nxd * kd;
                    e += w * e2[q], mxs += w * ux[q], mzs += w * uz[q], ts += w * t2[q];
                }
            const std::size_t c = g.cell(i, 0, k);
            eps_s[c] = e;
            if (e > 0) {
                mx[c] = mxs / e, mz[c] = mzs / e;
                theta[c] = std::max(theta_floor, ts / e);
            }
        }
    DpmStart out{initial_state(s, std::move(eps_s), true), f.real_attribute("/", "time_s")};
    TfmState& st = out.state;
    st.theta = std::move(theta);
    // Solids velocity on the inner faces: the solids-weighted mean of the two cells.
    for (int k = 0; k < g.n(2); ++k)
        for (int i = 1; i < g.n(0); ++i) {
            const std::size_t a = g.cell(i - 1, 0, k), b = g.cell(i, 0, k);
            const double w = st.eps_s[a] + st.eps_s[b];
            st.u_s[0][g.face(0, i, 0, k)] = w > 0 ? (st.eps_s[a] * mx[a] + st.eps_s[b] * mx[b]) / w : 0.0;
        }
    for (int k = 1; k < g.n(2); ++k)
        for (int i = 0; i < g.n(0); ++i) {
            const std::size_t a = g.cell(i, 0, k - 1), b = g.cell(i, 0, k);
            const double w = st.eps_s[a] + st.eps_s[b];
            st.u_s[2][g.face(2, i, 0, k)] = w > 0 ? (st.eps_s[a] * mz[a] + st.eps_s[b] * mz[b]) / w : 0.0;
        }
    return out;
}

}  // namespace mlf::tfm
