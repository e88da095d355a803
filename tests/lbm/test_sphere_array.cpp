// Sphere arrays: solid fraction achieved, no overlaps, reproducible from the seed, voxel links.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "lbm/voxel_geometry.hpp"

using namespace mlf::lbm;

TEST(SphereArray, LatticeArraysHaveTheirSolidFraction) {
    for (ArrayKind k : {ArrayKind::SimpleCubic, ArrayKind::BodyCentredCubic, ArrayKind::FaceCentredCubic}) {
        const double box = 30, phi = 0.3;
        const int n = spheres_per_unit_cell(k) * 8;
        const double d = std::cbrt(6 * phi * box * box * box / (M_PI * n));
        const SphereArray a = make_lattice_array(k, 2, box, d, {1.1, 2.2, 3.3});
        EXPECT_EQ(int(a.centres.size()), n);
        EXPECT_NEAR(a.solid_fraction(), phi, 1e-12);
        EXPECT_GT(minimum_gap(a), 0.0) << array_kind_name(k);
    }
}

TEST(SphereArray, ClosePackedLatticesTouch) {
    // FCC at its close packing pi/(3 sqrt 2): nearest neighbours exactly in contact.
    const double box = 20, phi = M_PI / (3 * std::sqrt(2.0));
    const double d = std::cbrt(6 * phi * box * box * box / (M_PI * 4));
    EXPECT_NEAR(minimum_gap(make_lattice_array(ArrayKind::FaceCentredCubic, 1, box, d, {0, 0, 0})), 0.0, 1e-9);
}

class RandomArray : public ::testing::TestWithParam<double> {};

TEST_P(RandomArray, ReachesPhiWithoutOverlap) {
    const double phi = GetParam();
    const int n = 40;
    const double box = 40;
    const double d = std::cbrt(6 * phi * box * box * box / (M_PI * n));
    const SphereArray a = make_random_array(n, box, d, 7);
    EXPECT_EQ(int(a.centres.size()), n);
    EXPECT_NEAR(a.solid_fraction(), phi, 1e-12);
    EXPECT_GE(minimum_gap(a), 0.0);
    for (const auto& c : a.centres)
        for (double x : c) {
            EXPECT_GE(x, 0.0);
            EXPECT_LT(x, box);
        }
}

INSTANTIATE_TEST_SUITE_P(Phi, RandomArray, ::testing::Values(0.1, 0.3, 0.5, 0.6));

TEST(SphereArray, RandomIsReproducibleFromSeed) {
    const SphereArray a = make_random_array(20, 30, 8, 42), b = make_random_array(20, 30, 8, 42),
                      c = make_random_array(20, 30, 8, 43);
    EXPECT_EQ(a.centres, b.centres);
    EXPECT_NE(a.centres, c.centres);
}

TEST(SphereArray, RejectsUnreachablePhi) { EXPECT_THROW(make_random_array(20, 20, 10, 1), mlf::InputError); }

TEST(VoxelGeometry, SolidFractionAndLinks) {
    // A sphere of diameter 16 in a 26^3 box: voxel phi near the true one, q in (0, 1].
    const double box = 26, d = std::cbrt(6 * 0.125 * box * box * box / M_PI);
    const VoxelGeometry g(make_lattice_array(ArrayKind::SimpleCubic, 1, box, d, {13.13, 13.07, 13.03}));
    EXPECT_NEAR(g.voxel_solid_fraction(), 0.125, 0.005);
    EXPECT_GT(g.links().size(), 1000u);
    double mean_q = 0;
    for (const auto& l : g.links()) {
        EXPECT_GT(l.q, 0.0);
        EXPECT_LE(l.q, 1.0);
        EXPECT_EQ(g.solid()[l.cell], 0);
        mean_q += l.q;
    }
    mean_q /= g.links().size();
    EXPECT_NEAR(mean_q, 0.5, 0.05);  // the surface cuts the links uniformly on average
}

TEST(VoxelGeometry, ArrayKindNames) {
    EXPECT_EQ(array_kind_from_name("bcc"), ArrayKind::BodyCentredCubic);
    EXPECT_THROW(array_kind_from_name("scc"), mlf::InputError);
}
