// The TFM's start from a DPM bed (tfm/dpm_initial_state.hpp): the solids volume and momentum of the
// DPM's cells carried onto a nested TFM grid exactly, θ floored, and a state for another box or a
// grid that is not nested rejected with both named.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "tests/tfm/tfm_test_setup.hpp"
#include "tfm/dpm_initial_state.hpp"

namespace {
namespace fs = std::filesystem;
using namespace mlf;

// A DPM state on nx x 1 x nz cells of a 0.04 x 0.01 x 0.12 m box: ε_s, u_s and θ vary per cell.
fs::path write_state(int nx, int nz, double width = 0.04) {
    const fs::path file = fs::temp_directory_path() / ("mlf_jet_state_" + std::to_string(::getpid()) + ".h5");
    std::vector<double> eps(nx * nz), us(3 * nx * nz, 0.0), th(nx * nz);
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            const int c = i + nx * k;
            eps[c] = k < nz / 2 ? 0.5 + 0.01 * i + 0.002 * k : 0.0;
            us[3 * c] = 0.01 * (i - nx / 2), us[3 * c + 2] = 0.02 * k;
            th[c] = eps[c] > 0 ? (i == 0 ? 1e-9 : 1e-4 * (1 + i)) : 0.0;
        }
    auto f = Hdf5File::create(file);
    const std::vector<double> box{width, 0.01, 0.12}, cells{double(nx), 1.0, double(nz)};
    f.set_attribute("/", "time_s", 0.123);
    f.set_attribute("/", "box_m", std::span<const double>(box));
    f.set_attribute("/", "cells", std::span<const double>(cells));
    const Shape s{std::size_t(nz), 1, std::size_t(nx)};
    f.write("/eps_s", std::span<const double>(eps), s, "1");
    f.write("/u_s", std::span<const double>(us), Shape{s[0], 1, s[2], 3}, "m/s");
    f.write("/theta", std::span<const double>(th), s, "m^2/s^2");
    f.close();
    return file;
}

double solids_volume(const tfm::TfmState& st, const grid::StaggeredGrid& g) {
    double v = 0;
    for (double e : st.eps_s.data) v += e * g.cell_volume();
    return v;
}
}  // namespace

TEST(DpmInitialState, SameGridCopiesAndNestedGridsConserveSolids) {
    const fs::path file = write_state(4, 12);
    const auto same = tfm::testing::box(4, 12, 0.04, 0.12, 0.1, true);
    const auto a = tfm::state_from_dpm(same, file);
    EXPECT_DOUBLE_EQ(a.dpm_time, 0.123);
    EXPECT_DOUBLE_EQ(a.state.eps_s[same.grid.cell(2, 0, 3)], 0.5 + 0.02 + 0.006);
    EXPECT_DOUBLE_EQ(a.state.theta[same.grid.cell(0, 0, 0)], tfm::kDpmThetaFloor);  // floored
    EXPECT_DOUBLE_EQ(a.state.theta[same.grid.cell(3, 0, 0)], 4e-4);
    EXPECT_DOUBLE_EQ(a.state.theta[same.grid.cell(3, 0, 10)], same.numerics.theta_initial);  // no solids
    for (auto [nx, nz] : {std::pair{2, 6}, std::pair{8, 24}}) {
        const auto s = tfm::testing::box(nx, nz, 0.04, 0.12, 0.1, true);
        const auto b = tfm::state_from_dpm(s, file);
        EXPECT_NEAR(solids_volume(b.state, s.grid), solids_volume(a.state, same.grid), 1e-15) << nx << " x " << nz;
    }
    // On the coarse grid a cell is the mean of its four DPM cells.
    const auto c2 = tfm::testing::box(2, 6, 0.04, 0.12, 0.1, true);
    const auto b = tfm::state_from_dpm(c2, file);
    const double expect = 0.25 * (a.state.eps_s[same.grid.cell(0, 0, 0)] + a.state.eps_s[same.grid.cell(1, 0, 0)] +
                                  a.state.eps_s[same.grid.cell(0, 0, 1)] + a.state.eps_s[same.grid.cell(1, 0, 1)]);
    EXPECT_NEAR(b.state.eps_s[c2.grid.cell(0, 0, 0)], expect, 1e-15);
    fs::remove(file);
}

TEST(DpmInitialState, AnotherBoxOrAGridNotNestedIsBadInput) {
    const fs::path file = write_state(4, 12, 0.05);
    try {
        tfm::state_from_dpm(tfm::testing::box(4, 12, 0.04, 0.12, 0.1, true), file);
        FAIL() << "no error for another box";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("0.05 x 0.01 x 0.12"), std::string::npos) << m;
        EXPECT_NE(m.find("0.04 x 0.01 x 0.12"), std::string::npos) << m;
    }
    fs::remove(file);
    const fs::path same_box = write_state(4, 12);
    try {
        tfm::state_from_dpm(tfm::testing::box(3, 12, 0.04, 0.12, 0.1, true), same_box);
        FAIL() << "no error for a grid that is not nested";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("4 x 1 x 12"), std::string::npos) << m;
        EXPECT_NE(m.find("3 x 12"), std::string::npos) << m;
    }
    fs::remove(same_box);
}
