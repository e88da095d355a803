// Fits against data with known truth (docs/physics/tfm.md §5): recovery within the reported uncertainty,
// calibration of that uncertainty over 200 noisy data sets, exact reproduction of BVK, and the
// autodiff built-in form against the same form written as a muparser expression.
#include <cmath>

#include <gtest/gtest.h>

#include "closures/drag/bvk.hpp"
#include "fitting/drag_fit.hpp"
#include "tests/fitting/fit_test_data.hpp"

namespace mlf::fitting {
namespace {

const std::vector<double> kPhi{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
const std::vector<double> kRe{1.0, 3.0, 10.0, 30.0, 100.0, 300.0};

// BVK-like with chosen coefficients (not the published ones) as the truth.
struct Truth {
    std::vector<double> p{9.0, 2.0, 0.5, 3.0, 8.4, 0.343, 3.0, 4.0};
    double operator()(double phi, double re) const { return drag::BvkLike::F_d(phi, re, p.data()); }
};

const std::string kBvkExpression =
    "a_carman*phi/(1-phi)^2 + (1-phi)^2*(1+b_sqrt*sqrt(phi)) + c_inertia*re/(24*(1-phi)^2)*"
    "(1/(1-phi) + d_phi*phi*(1-phi) + e_re*re^(-0.343))/(1 + 10^(3*phi)*re^(-(1+4*phi)/2))";

TEST(DragFit, RecoversParametersWithinReportedUncertainty) {
    std::mt19937_64 rng(12345);
    const Truth truth;
    for (bool weighted : {false, true}) {
        const DragData d = test::synthetic(truth, kPhi, kRe, 0.02, &rng, weighted);
        DragFitSetup setup = make_fit_setup("bvk_like", "", {}, {});  // default free: a, b, c, d, e
        const DragFitResult r = fit_drag(d, setup);
        ASSERT_TRUE(r.covariance_ok);
        ASSERT_EQ(r.free.size(), 5u);
        for (std::size_t k = 0; k < r.free.size(); ++k) {
            const double dev = std::abs(r.free_values[k] - truth.p[k]);
            EXPECT_LT(dev, 3.0 * r.standard_errors[k]) << r.free[k] << " = " << r.free_values[k] << " +- "
                                                       << r.standard_errors[k] << ", true " << truth.p[k];
            std::printf("%s %s: %.5g +- %.3g (true %.5g, %.2f sigma)\n", weighted ? "weighted" : "relative",
                        r.free[k].c_str(), r.free_values[k], r.standard_errors[k], truth.p[k],
                        dev / r.standard_errors[k]);
        }
        // The residual scatter is the noise: N·RMS²/0.02² follows χ² with N−P = 31 degrees of freedom,
        // whose 0.05 % and 99.95 % quantiles are about 13 and 63.
        std::printf("%s: RMS %.4f, CV RMS %.4f, reduced chi2 %.3f\n", weighted ? "weighted" : "relative",
                    r.rms_rel_error, r.cv_rms_rel_error, r.reduced_chi2);
        EXPECT_GT(r.rms_rel_error, 0.02 * std::sqrt(13.0 / 36.0));
        EXPECT_LT(r.rms_rel_error, 0.02 * std::sqrt(63.0 / 36.0));
        EXPECT_GT(r.cv_rms_rel_error, r.rms_rel_error * 0.9);  // held-out error is not below the fit error
        EXPECT_LT(r.cv_rms_rel_error, 0.035);
        if (weighted) {  // χ²/31 within the same quantiles
            EXPECT_GT(r.reduced_chi2, 13.0 / 31.0);
            EXPECT_LT(r.reduced_chi2, 63.0 / 31.0);
        }
    }
}

// 200 data sets with 2 % noise: the 1σ intervals (from the unweighted fit, covariance scaled by
// 2·cost/(N−P)) must cover the truth 60–76 % of the time (68.3 % ideal; 66.7 % for Student's t
// with 15 degrees of freedom).
TEST(DragFit, UncertaintyCalibrationOver200DataSets) {
    std::mt19937_64 rng(2026);
    const Truth truth;
    const std::vector<double> phis{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, res{1.0, 10.0, 100.0};
    DragFitSetup setup = make_fit_setup("bvk_like", "", {}, {"a_carman", "b_sqrt", "c_inertia"});
    setup.folds = 0;
    setup.parameters[0].initial = 10.0;  // start away from the truth
    setup.parameters[1].initial = 1.5;
    setup.parameters[2].initial = 0.413;
    for (auto& p : setup.parameters)
        if (!p.free) p.initial = truth.p[&p - setup.parameters.data()];
    int covered = 0, trials = 0;
    for (int set = 0; set < 200; ++set) {
        const DragData d = test::synthetic(truth, phis, res, 0.02, &rng);
        const DragFitResult r = fit_drag(d, setup);
        ASSERT_TRUE(r.covariance_ok);
        for (std::size_t k = 0; k < r.free.size(); ++k) {
            covered += std::abs(r.free_values[k] - truth.p[k]) <= r.standard_errors[k];
            ++trials;
        }
    }
    const double coverage = double(covered) / trials;
    std::printf("1-sigma coverage over 200 data sets x 3 parameters: %.3f (%d of %d)\n", coverage, covered, trials);
    EXPECT_GE(coverage, 0.60);
    EXPECT_LE(coverage, 0.76);
}

TEST(DragFit, BvkLikeReproducesBvkFromAPerturbedStart) {
    const drag::Bvk bvk;
    const DragData d = test::synthetic([&](double phi, double re) { return bvk.F_d(phi, re); }, kPhi,
                                       {0.5, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0}, 0.0, nullptr);
    DragFitSetup setup = make_fit_setup("bvk_like", "", {"a_carman=13", "b_sqrt=1.0", "c_inertia=0.3", "d_phi=4",
                                                         "e_re=6"},
                                        {});
    const DragFitResult r = fit_drag(d, setup);
    std::printf("BVK-like fit to BVK: RMS %.3g, max %.3g\n", r.rms_rel_error, r.max_rel_error);
    EXPECT_LE(r.rms_rel_error, 0.005);
    const double published[] = {10.0, 1.5, 0.413, 3.0, 8.4};
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(r.free_values[k], published[k], 1e-5 * published[k]) << r.free[k];
}

TEST(DragFit, ExpressionFormMatchesBuiltInForm) {
    std::mt19937_64 rng(7);
    const DragData d = test::synthetic(Truth{}, kPhi, kRe, 0.02, &rng);
    DragFitSetup form = make_fit_setup("bvk_like", "", {}, {});
    form.folds = 0;
    DragFitSetup expr = make_fit_setup("", kBvkExpression,
                                       {"a_carman=10", "b_sqrt=1.5", "c_inertia=0.413", "d_phi=3", "e_re=8.4"}, {});
    expr.folds = 0;
    const DragFitResult a = fit_drag(d, form), b = fit_drag(d, expr);
    ASSERT_EQ(a.free, b.free);
    for (std::size_t k = 0; k < a.free.size(); ++k) {
        EXPECT_NEAR(b.free_values[k], a.free_values[k], 1e-6 * std::abs(a.free_values[k])) << a.free[k];
        EXPECT_NEAR(b.standard_errors[k], a.standard_errors[k], 1e-4 * a.standard_errors[k]) << a.free[k];
        std::printf("%s: form %.10g, expression %.10g (rel. diff %.2g)\n", a.free[k].c_str(), a.free_values[k],
                    b.free_values[k], std::abs(b.free_values[k] / a.free_values[k] - 1));
    }
}

TEST(DragFit, RobustLossResistsAnOutlier) {
    std::mt19937_64 rng(99);
    const Truth truth;
    DragData d = test::synthetic(truth, kPhi, kRe, 0.02, &rng);
    d.F[7] *= 3.0;  // one gross outlier
    DragFitSetup plain = make_fit_setup("bvk_like", "", {}, {"a_carman", "b_sqrt", "c_inertia"});
    DragFitSetup huber = plain;
    huber.loss = "huber";
    plain.folds = huber.folds = 0;
    for (auto& p : plain.parameters) p.initial = truth.p[&p - plain.parameters.data()];
    for (auto& p : huber.parameters) p.initial = truth.p[&p - huber.parameters.data()];
    const DragFitResult rp = fit_drag(d, plain), rh = fit_drag(d, huber);
    double ep = 0, eh = 0;
    for (int k = 0; k < 3; ++k) {
        ep += std::pow((rp.free_values[k] - truth.p[k]) / truth.p[k], 2);
        eh += std::pow((rh.free_values[k] - truth.p[k]) / truth.p[k], 2);
    }
    EXPECT_LT(std::sqrt(eh), 0.5 * std::sqrt(ep));
}

TEST(DragFit, WarnsOnBoundAndCorrelation) {
    std::mt19937_64 rng(3);
    const DragData d = test::synthetic(Truth{}, kPhi, kRe, 0.02, &rng);
    // The truth is a_carman = 9; bounds [9.5, 9.8] hold it on the lower bound.
    const DragFitSetup s = make_fit_setup("bvk_like", "", {"a_carman=9.6:9.5:9.8"}, {"a_carman", "b_sqrt"});
    const DragFitResult r = fit_drag(d, s);
    bool bound = false;
    for (const auto& w : r.warnings) bound = bound || w.find("a_carman ended on its lower bound") != std::string::npos;
    EXPECT_TRUE(bound);
    EXPECT_NEAR(r.free_values[0], 9.5, 1e-6);
    // tenneti_like: b_phi and c_cbrt are nearly collinear on this grid.
    const DragFitResult t = fit_drag(d, make_fit_setup("tenneti_like", "", {}, {}));
    bool corr = false;
    for (const auto& w : t.warnings) corr = corr || w.find("strongly correlated") != std::string::npos;
    EXPECT_TRUE(corr);
}

}  // namespace
}  // namespace mlf::fitting
