// Every drag law against the tables of docs/physics/drag.md §2.12 (computed from the same formulas, so
// independent implementations agree to the four digits printed: tolerance 0.1 %, or half a unit
// of the last printed digit where the table rounds harder), the F_d/F_t/β relations of §1, the
// Gidaspow discontinuity, and the extrapolation flag.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "closures/drag_law.hpp"
#include "core/errors.hpp"

namespace {

using mlf::make_drag_law;

// Relative tolerance 0.1 %, but never tighter than the table's rounding (half a unit in the last digit).
void expect_table_value(const std::string& law, double phi, double re, double expected, double last_digit) {
    const double value = make_drag_law(law).F_d(phi, re);
    const double tol = std::max(1e-3 * std::abs(expected), 0.5 * last_digit);
    EXPECT_NEAR(value, expected, tol) << law << " at phi = " << phi << ", Re = " << re;
}

struct Column {
    std::string law;
    std::vector<double> values;
};

const std::vector<double> kStokesPhi{0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};

TEST(DragLawTable, StokesLimit) {
    // docs/physics/drag.md §2.12, Re -> 0 (evaluated at Re = 0). MFiX-KH at 0.01 uses its dilute branch
    // (0.99).
    const std::vector<Column> columns{
        {"bvk", {1.229, 1.759, 2.429, 4.194, 7.015, 11.813, 20.515, 37.846}},
        {"van_der_hoef", {1.229, 1.759, 2.429, 4.194, 7.015, 11.813, 20.515, 37.846}},
        {"koch_hill", {1.256, 1.842, 2.541, 4.173, 6.606, 11.111, 20.000, 37.500}},
        {"koch_hill_mfix", {0.990, 1.888, 2.632, 4.358, 6.895, 11.111, 20.000, 37.500}},
        {"tenneti", {1.186, 1.636, 2.257, 3.926, 6.535, 10.871, 18.668, 34.363}},
        {"ergun", {0.085, 0.462, 1.029, 2.604, 5.102, 9.259, 16.667, 31.250}},
        {"wen_yu", {1.037, 1.206, 1.469, 2.258, 3.676, 6.453, 12.553, 28.345}},
        {"syamlal_obrien", {1.001, 1.187, 1.485, 2.418, 4.203, 7.957, 16.925, 42.633}},
        {"carman_kozeny", {0.102, 0.554, 1.235, 3.125, 6.122, 11.111, 20.000, 37.500}},
    };
    for (const auto& c : columns)
        for (std::size_t i = 0; i < kStokesPhi.size(); ++i)
            expect_table_value(c.law, kStokesPhi[i], 0.0, c.values[i], 1e-3);
}

TEST(DragLawTable, KochHillMfixBlendedBranchAtItsLimit) {
    // Footnote (a): the blended branch evaluated at phi = 0.01 gives 1.266; just above 0.01 the
    // law takes that branch.
    EXPECT_NEAR(make_drag_law("koch_hill_mfix").F_d(0.0100001, 0.0), 1.266, 0.0015);
}

const std::vector<double> kFinitePhi{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};

void check_finite_re(double re, const std::vector<Column>& columns) {
    for (const auto& c : columns)
        for (std::size_t i = 0; i < kFinitePhi.size(); ++i) expect_table_value(c.law, kFinitePhi[i], re, c.values[i], 1e-2);
}

TEST(DragLawTable, ReynoldsTen) {
    check_finite_re(10.0, {
                              {"bvk", {3.22, 5.19, 8.28, 13.46, 22.77, 41.19}},
                              {"tenneti", {3.17, 5.13, 8.21, 13.30, 22.37, 40.46}},
                              {"tang", {3.62, 5.67, 9.01, 14.79, 25.67, 48.85}},
                              {"koch_hill", {3.12, 4.89, 7.55, 12.46, 22.29, 42.42}},
                              {"koch_hill_mfix", {3.33, 5.46, 8.44, 12.46, 22.29, 42.42}},
                              {"ergun", {2.23, 4.12, 7.09, 11.96, 20.56, 37.33}},
                              {"wen_yu", {2.54, 3.91, 6.36, 11.16, 21.71, 49.03}},
                          });
}

TEST(DragLawTable, ReynoldsHundred) {
    check_finite_re(100.0, {
                               {"bvk", {8.55, 12.95, 19.69, 30.74, 50.41, 89.79}},
                               {"tenneti", {6.72, 10.08, 15.64, 24.79, 40.71, 71.87}},
                               {"tang", {8.10, 11.75, 17.37, 26.78, 44.44, 83.82}},
                               {"koch_hill", {8.29, 11.39, 16.02, 24.62, 42.89, 86.70}},
                               {"koch_hill_mfix", {8.50, 11.96, 16.91, 24.62, 42.89, 86.70}},
                               {"ergun", {13.03, 17.80, 24.94, 36.27, 55.56, 92.01}},
                               {"wen_yu", {6.68, 10.27, 16.72, 29.35, 57.10, 128.94}},
                           });
}

TEST(DragLawTable, ReynoldsThreeHundred) {
    check_finite_re(300.0, {
                               {"bvk", {18.22, 27.19, 40.71, 62.58, 101.33, 179.51}},
                               {"tenneti", {11.83, 17.56, 27.52, 44.03, 72.39, 127.51}},
                               {"tang", {14.59, 21.18, 30.58, 45.11, 70.66, 125.64}},
                               {"koch_hill", {19.79, 25.83, 34.84, 51.65, 88.68, 185.11}},
                               {"koch_hill_mfix", {20.00, 26.40, 35.73, 51.65, 88.68, 185.11}},
                               {"ergun", {37.04, 48.18, 64.63, 90.28, 133.33, 213.54}},
                               {"wen_yu", {12.56, 19.30, 31.43, 55.16, 107.32, 242.32}},
                           });
}

TEST(DragLawTable, TextValues) {
    // docs/physics/conventions.md §1 trap 3: BVK at phi = 0.3, Re = 100 is 19.69 (not 11.86 of the precedence
    // bug).
    EXPECT_NEAR(make_drag_law("bvk").F_d(0.3, 100.0), 19.69, 0.005);
    // §2.1: isolated sphere.
    EXPECT_DOUBLE_EQ(make_drag_law("schiller_naumann").F_d(0.001, 0.0), 1.0);
    EXPECT_NEAR(make_drag_law("schiller_naumann").F_d(0.001, 100.0), 1.0 + 0.15 * std::pow(100.0, 0.687), 1e-12);
    // §2.5 HKL F0 = F_t: 1.269, 2.823, 9.437, 40.000 at phi = 0.01, 0.1, 0.3, 0.5.
    const auto kh = make_drag_law("koch_hill");
    EXPECT_NEAR(kh.F_t(0.01, 0.0), 1.269, 0.0015);
    EXPECT_NEAR(kh.F_t(0.1, 0.0), 2.823, 0.0015);
    EXPECT_NEAR(kh.F_t(0.3, 0.0), 9.437, 0.0015);
    EXPECT_NEAR(kh.F_t(0.5, 0.0), 40.000, 0.0015);
    // §2.5: the two Koch-Hill Stokes branches meet to within 1 % at phi = 0.4 (18.33 vs 18.52).
    EXPECT_NEAR(mlf::drag::koch_hill_stokes_F0(0.4 - 1e-12, 16.14), 18.33, 0.01);
    EXPECT_NEAR(mlf::drag::koch_hill_stokes_F0(0.4, 16.14), 18.52, 0.01);
    // §2.10: Syamlal-O'Brien is non-monotonic in Re at phi = 0.6: 42.6 at Re -> 0, 25.3 at Re = 10.
    EXPECT_NEAR(make_drag_law("syamlal_obrien").F_d(0.6, 10.0), 25.3, 0.05);
}

TEST(DragLawRelations, FdFtBeta) {
    const double mu = 1.8e-5, d = 2.5e-3, rho = 1.2;
    for (const auto& name : mlf::drag_registry().names()) {
        const auto law = make_drag_law(name);
        for (double phi : {0.05, 0.2, 0.45}) {
            for (double re : {0.5, 20.0, 200.0}) {
                const double F_d = law.F_d(phi, re);
                // F_t = F_d/(1-phi)
                EXPECT_NEAR(law.F_t(phi, re), F_d / (1 - phi), 1e-12 * F_d) << name;
                // beta = 18 mu phi (1-phi) F_d / d^2 = 18 mu phi (1-phi)^2 F_t / d^2, and its inverse.
                const double beta = mlf::beta_from_F_d(F_d, phi, mu, d);
                EXPECT_NEAR(beta, 18 * mu * phi * (1 - phi) * (1 - phi) * law.F_t(phi, re) / (d * d), 1e-10 * beta);
                EXPECT_NEAR(mlf::F_d_from_beta(beta, phi, mu, d), F_d, 1e-10 * F_d);
                // beta from the flow state uses Re = rho d (1-phi)|u-v|/mu.
                const double slip = re * mu / (rho * d * (1 - phi));
                EXPECT_NEAR(law.beta(phi, rho, mu, d, slip), beta, 1e-9 * beta) << name;
                // In a fixed bed the force per volume beta*|u-v| equals n * f_d with n = phi/V_p and
                // f_d = 3 pi mu d U_s F_d (docs/physics/conventions.md §1).
                const double V_p = M_PI * d * d * d / 6.0;
                const double n_f_d = phi / V_p * mlf::drag_force_on_particle(F_d, mu, d, (1 - phi) * slip);
                EXPECT_NEAR(beta * slip, n_f_d, 1e-9 * n_f_d) << name;
            }
        }
    }
}

TEST(DragLawBehaviour, GidaspowJumpsAtPorosityPointEight) {
    // docs/physics/drag.md §2.4: at Re = 100 the switch jumps from 17.80 (Ergun) to 10.27 (Wen-Yu) at phi =
    // 0.2.
    const auto g = make_drag_law("gidaspow");
    EXPECT_NEAR(g.F_d(0.2, 100.0), 17.80, 0.01);
    EXPECT_NEAR(g.F_d(0.2 - 1e-9, 100.0), 10.27, 0.01);
    // The min(Ergun, Wen-Yu) remedy is continuous there.
    const auto m = make_drag_law("ergun_wen_yu_min");
    EXPECT_NEAR(m.F_d(0.2, 100.0), m.F_d(0.2 - 1e-9, 100.0), 1e-6);
    // It picks Wen-Yu up to phi ~ 0.49 at Re = 100 (docs/physics/drag.md §2.4).
    EXPECT_DOUBLE_EQ(m.F_d(0.48, 100.0), make_drag_law("wen_yu").F_d(0.48, 100.0));
    EXPECT_DOUBLE_EQ(m.F_d(0.50, 100.0), make_drag_law("ergun").F_d(0.50, 100.0));
}

TEST(DragLawBehaviour, ExtrapolationIsFlaggedNotHidden) {
    const auto tenneti = make_drag_law("tenneti");  // phi 0.1-0.5, Re <= 300
    EXPECT_FALSE(tenneti.extrapolated(0.3, 100.0));
    EXPECT_TRUE(tenneti.extrapolated(0.6, 100.0));
    EXPECT_TRUE(tenneti.extrapolated(0.3, 500.0));
    EXPECT_TRUE(std::isfinite(tenneti.F_d(0.6, 500.0)));  // the value is still returned
    const auto vdh = make_drag_law("van_der_hoef");  // Stokes only
    EXPECT_TRUE(vdh.extrapolated(0.3, 50.0));
}

TEST(DragLawBehaviour, EveryLawIsFiniteAndPositiveOverItsRange) {
    for (const auto& name : mlf::drag_registry().names()) {
        const auto law = make_drag_law(name);
        for (double phi = 0.005; phi < 0.65; phi += 0.01)
            for (double re : {0.0, 1e-3, 1.0, 10.0, 100.0, 999.0, 2000.0}) {
                const double F = law.F_d(phi, re);
                EXPECT_TRUE(std::isfinite(F) && F > 0) << name << " phi " << phi << " Re " << re;
            }
    }
}

TEST(DragLawRegistry, UnknownNameSuggestsNearest) {
    try {
        make_drag_law("koch_hil");
        FAIL() << "no exception";
    } catch (const mlf::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean 'koch_hill'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(mlf::check_drag_arguments(0.0, 1.0), mlf::InputError);
    EXPECT_THROW(mlf::check_drag_arguments(1.0, 1.0), mlf::InputError);
    EXPECT_THROW(mlf::check_drag_arguments(0.3, -1.0), mlf::InputError);
    EXPECT_NO_THROW(mlf::check_drag_arguments(0.3, 0.0));
}

TEST(DragLawPolydisperse, MonodisperseAndSauterMean) {
    // y = 1: (1-phi) + phi + 0.064 (1-phi)
    EXPECT_NEAR(mlf::drag::polydisperse_factor(0.4, 1.0), 1.0 + 0.064 * 0.6, 1e-14);
    EXPECT_NEAR(mlf::drag::polydisperse_factor(0.4, 1.0, false), 1.0, 1e-14);
    // Two classes of equal volume, d = 1 and 2 mm: Sauter mean 1/(0.5/1 + 0.5/2) = 4/3 mm.
    EXPECT_NEAR(mlf::drag::sauter_mean_diameter({0.2, 0.2}, {1e-3, 2e-3}), 4.0e-3 / 3.0, 1e-15);
}

}  // namespace
