// The region a drag law is built on (closures/drag/drag_span.hpp) and the fitted law's join to an
// outer law (closures/drag/fitted_drag.hpp):
//   - the hull of constructed points: vertices, inside/outside, exact distances to edges and
//     corners, the Stokes extension to Re_0, degenerate hulls (a point, a segment);
//   - the join on a constructed fit that differs from BVK by +20 %: fitted form inside the hull,
//     BVK beyond the band, and across both borders of the band no jump in F_d above 0.5 % and a
//     first derivative that is continuous (one-sided difference quotients agree);
//   - the delta-method standard error against the exact variance of a law linear in its parameters;
//   - an unknown outer law in a law file: InputError with file:line and the nearest name.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "closures/drag_law.hpp"
#include "core/errors.hpp"

namespace mlf {
namespace {

using drag::DragSpan;

std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("mlf_test_drag_span_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir / name;
}

// A square in (φ, log10 Re): φ 0.1–0.5, Re 1–100 (y 0–2), with an interior point.
DragSpan square() { return DragSpan::hull({0.1, 0.5, 0.5, 0.1, 0.3}, {1.0, 1.0, 100.0, 100.0, 10.0}); }

TEST(DragSpan, HullOfASquare) {
    const DragSpan s = square();
    ASSERT_TRUE(s.is_hull());
    EXPECT_EQ(s.vertices().size(), 4u);  // the interior point is not a vertex
    EXPECT_TRUE(s.contains(0.3, 10.0));
    EXPECT_TRUE(s.contains(0.1, 1.0));    // a corner
    EXPECT_TRUE(s.contains(0.5, 30.0));   // on an edge
    EXPECT_FALSE(s.contains(0.51, 10.0));
    EXPECT_FALSE(s.contains(0.3, 0.9));
    EXPECT_FALSE(s.contains(0.3, 101.0));
    // Distances in the scaled plane (φ/0.05, log10 Re/0.5): to an edge and to a corner.
    EXPECT_NEAR(s.distance(0.6, 10.0, 0.05, 0.5), 2.0, 1e-12);             // 0.1 beyond φ = 0.5
    EXPECT_NEAR(s.distance(0.3, 1000.0, 0.05, 0.5), 2.0, 1e-12);           // one decade above
    EXPECT_NEAR(s.distance(0.55, 1000.0, 0.05, 0.5), std::hypot(1.0, 2.0), 1e-12);  // corner (0.5, 2)
    EXPECT_EQ(s.distance(0.2, 5.0, 0.05, 0.5), 0.0);
}

TEST(DragSpan, TrianglePointsOnBothSidesOfTheHypotenuse) {
    // Vertices (0.1, 0), (0.5, 0), (0.1, 2): the hypotenuse y = 2 − 5(φ − 0.1).
    const DragSpan s = DragSpan::hull({0.1, 0.5, 0.1}, {1.0, 1.0, 100.0});
    EXPECT_TRUE(s.contains(0.2, std::pow(10.0, 1.49)));   // y = 1.5 on it; 1.49 just inside
    EXPECT_FALSE(s.contains(0.2, std::pow(10.0, 1.51)));
    // Unscaled distance from (0.5, 2) to the line 5φ + y − 2.5 = 0: |2.5 + 2 − 2.5|/√26.
    EXPECT_NEAR(s.distance(0.5, 100.0, 1.0, 1.0), 2.0 / std::sqrt(26.0), 1e-12);
}

TEST(DragSpan, StokesPointsStandForSmallerRe) {
    // Stokes-flow points (Re ≤ 0.01) extend to Re_0 = 1e-3; a finite-Re point does not.
    const DragSpan s = DragSpan::hull({0.1, 0.5, 0.1, 0.5}, {0.002, 0.002, 10.0, 10.0});
    EXPECT_TRUE(s.contains(0.3, 0.0));
    EXPECT_TRUE(s.contains(0.3, 1e-6));
    EXPECT_TRUE(s.contains(0.3, 0.0015));
    const DragSpan t = DragSpan::hull({0.1, 0.5, 0.1, 0.5}, {0.1, 0.1, 10.0, 10.0});
    EXPECT_FALSE(t.contains(0.3, 0.05));
    EXPECT_NEAR(t.distance(0.3, 0.01, 1.0, 1.0), 1.0, 1e-12);  // one decade below y = −1
}

TEST(DragSpan, DegenerateHulls) {
    const DragSpan point = DragSpan::hull({0.3}, {10.0});
    EXPECT_TRUE(point.contains(0.3, 10.0));
    EXPECT_FALSE(point.contains(0.31, 10.0));
    EXPECT_NEAR(point.distance(0.4, 10.0, 0.05, 0.5), 2.0, 1e-12);
    // Four φ at one finite Re: a segment.
    const DragSpan seg = DragSpan::hull({0.1, 0.2, 0.3, 0.4}, {50.0, 50.0, 50.0, 50.0});
    EXPECT_EQ(seg.vertices().size(), 2u);
    EXPECT_TRUE(seg.contains(0.25, 50.0));
    EXPECT_FALSE(seg.contains(0.25, 60.0));
    EXPECT_NEAR(seg.distance(0.25, 500.0, 0.05, 0.5), 2.0, 1e-12);
    EXPECT_THROW(DragSpan::hull({}, {}), InputError);
    EXPECT_THROW(DragSpan::hull({0.1, 0.2}, {1.0}), InputError);
}

TEST(DragSpan, BoxIsTheDeclaredValidityRange) {
    const DragLaw bvk = make_drag_law("bvk");  // φ 0.1–0.6, Re 0–1000
    ASSERT_TRUE(bvk.span().is_box());
    EXPECT_FALSE(bvk.extrapolated(0.1, 0.0));
    EXPECT_FALSE(bvk.extrapolated(0.6, 1000.0));
    EXPECT_TRUE(bvk.extrapolated(0.05, 10.0));
    EXPECT_TRUE(bvk.extrapolated(0.3, 1001.0));
}

// A constructed fit: BVK's form with every coefficient of the Carman and inertial terms raised
// (F_fit ≈ 1.2 F_bvk), on a square table, joined to BVK.
drag::FittedLawSpec constructed_fit() {
    drag::FittedLawSpec s;
    s.form = "bvk_like";
    for (const auto& p : drag::form_parameters(drag::BvkLike{})) {
        s.names.emplace_back(p.name);
        s.values.push_back(p.published);
    }
    s.values[0] *= 1.2;  // a_carman
    s.values[1] *= 1.2;  // b_sqrt
    s.values[2] *= 1.2;  // c_inertia
    s.free = {"a_carman", "c_inertia"};
    s.covariance = {0.04, 0.001, 0.001, 0.0004};
    s.phi_min = 0.1, s.phi_max = 0.5, s.re_min = 1, s.re_max = 100;
    s.span_phi = {0.1, 0.5, 0.5, 0.1};
    s.span_re = {1.0, 1.0, 100.0, 100.0};
    s.outside = "bvk";
    return s;
}

TEST(FittedJoin, FittedInsideOuterBeyondTheBand) {
    const drag::FittedDrag law(constructed_fit());
    const drag::Bvk bvk;
    EXPECT_DOUBLE_EQ(law.F_d(0.3, 10.0), law.eval_form(0.3, 10.0));
    EXPECT_DOUBLE_EQ(law.F_d(0.5, 100.0), law.eval_form(0.5, 100.0));
    EXPECT_DOUBLE_EQ(law.F_d(0.56, 10.0), bvk.F_d(0.56, 10.0));   // 0.06 > b_φ beyond φ = 0.5
    EXPECT_DOUBLE_EQ(law.F_d(0.3, 400.0), bvk.F_d(0.3, 400.0));   // 0.6 decade > b_y above Re = 100
    EXPECT_GT(law.eval_form(0.3, 10.0) / bvk.F_d(0.3, 10.0), 1.15);  // the two laws do differ
    // Half way through the band: s(1/2) = 1/2.
    EXPECT_NEAR(law.F_d(0.525, 10.0), 0.5 * (law.eval_form(0.525, 10.0) + bvk.F_d(0.525, 10.0)), 1e-12);
    const DragLaw named(DragVariant{law}, ModelInfo{"fitted:x", "", "", "", ""}, law.info());
    EXPECT_FALSE(named.extrapolated(0.3, 10.0));
    EXPECT_TRUE(named.extrapolated(0.52, 10.0));  // in the band: not the fitted form alone
}

// Across a border at x0 along a line through (φ, log10 Re): |F(x0+h) − F(x0−h)|/F < 0.5 % and the
// one-sided derivatives (F(x0+2h) − F(x0+h))/h and (F(x0−h) − F(x0−2h))/h agree to O(h) relative to
// the derivative scale of the laws.
template <class F>
void expect_c1_at(F&& f, double x0, const char* what) {
    const double h = 1e-5;
    const double jump = std::abs(f(x0 + h) - f(x0 - h)) / f(x0);
    EXPECT_LT(jump, 0.005) << what;
    const double right = (f(x0 + 2 * h) - f(x0 + h)) / h, left = (f(x0 - h) - f(x0 - 2 * h)) / h;
    const double scale = std::abs(f(x0 + 0.05) - f(x0 - 0.05)) / 0.1 + 1e-3 * f(x0);
    EXPECT_LT(std::abs(right - left), 1e-2 * scale) << what << ": left " << left << ", right " << right;
}

TEST(FittedJoin, ContinuousWithContinuousDerivativeAcrossBothBorders) {
    const drag::FittedDrag law(constructed_fit());
    // Along φ at Re = 10: the hull ends at φ = 0.5, the band at 0.55.
    auto along_phi = [&](double phi) { return law.F_d(phi, 10.0); };
    expect_c1_at(along_phi, 0.5, "hull border in phi");
    expect_c1_at(along_phi, 0.55, "band border in phi");
    // Along log10 Re at φ = 0.3: the hull ends at y = 2, the band at 2.5; and below at y = 0, −0.5.
    auto along_y = [&](double y) { return law.F_d(0.3, std::pow(10.0, y)); };
    expect_c1_at(along_y, 2.0, "hull border in log10 Re");
    expect_c1_at(along_y, 2.5, "band border in log10 Re");
    expect_c1_at(along_y, 0.0, "hull border at low Re");
    expect_c1_at(along_y, -0.5, "band border at low Re");
    // Round a corner of the hull (0.5, y = 2) on a circle of radius 0.6 band units: no jump anywhere.
    double worst = 0.0;
    const int n = 2000;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n, b = 2 * M_PI * (k + 1) / n;
        auto at = [&](double t) { return law.F_d(0.5 + 0.03 * std::cos(t), std::pow(10.0, 2.0 + 0.3 * std::sin(t))); };
        worst = std::max(worst, std::abs(at(b) - at(a)) / at(a));
    }
    EXPECT_LT(worst, 0.005);
}

TEST(FittedJoin, DeltaMethodStandardErrorOfALinearLaw) {
    // F_d = a + b Re: σ² = C_aa + 2 Re C_ab + Re² C_bb exactly.
    drag::FittedLawSpec s;
    s.form = "expression";
    s.expression = "a + b*re";
    s.names = {"a", "b"};
    s.values = {3.0, 0.2};
    s.free = {"a", "b"};
    s.covariance = {0.04, -0.002, -0.002, 0.0004};
    const drag::FittedDrag law(s);
    for (double re : {0.0, 1.0, 10.0, 100.0}) {
        const double exact = std::sqrt(0.04 - 2 * 0.002 * re + 0.0004 * re * re);
        EXPECT_NEAR(law.standard_error(0.3, re), exact, 1e-7 * (exact + 1.0)) << re;
    }
    // Joined: the weight of the fitted part scales it; beyond the band it is zero.
    s.span_phi = {0.1, 0.5, 0.5, 0.1};
    s.span_re = {1.0, 1.0, 100.0, 100.0};
    s.outside = "bvk";
    const drag::FittedDrag joined(s);
    EXPECT_NEAR(joined.standard_error(0.3, 10.0), law.standard_error(0.3, 10.0), 1e-12);
    EXPECT_NEAR(joined.standard_error(0.525, 10.0), 0.5 * law.standard_error(0.525, 10.0), 1e-9);
    EXPECT_EQ(joined.standard_error(0.3, 1000.0), 0.0);
}

TEST(FittedJoin, LawFileRoundTripAndUnknownOuterLaw) {
    const auto spec = constructed_fit();
    const auto file = scratch("joined.toml");
    drag::write_fitted_law(file, spec);
    const auto back = drag::read_fitted_law(file);
    EXPECT_EQ(back.outside, "bvk");
    EXPECT_EQ(back.span_phi, spec.span_phi);
    EXPECT_EQ(back.span_re, spec.span_re);
    const DragLaw law = make_drag_law("fitted:" + file.string());
    EXPECT_TRUE(law.span().is_hull());
    EXPECT_NEAR(law.F_d(0.56, 10.0), drag::Bvk{}.F_d(0.56, 10.0), 1e-12);
    // An outer law that does not exist: file:line: outside, with the nearest name.
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto pos = text.find("outside = \"bvk\"");
    ASSERT_NE(pos, std::string::npos);
    text.replace(pos, 15, "outside = \"bvx\"");
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
    const auto bad = scratch("bad_outer.toml");
    std::ofstream(bad) << text;
    try {
        drag::read_fitted_law(bad);
        FAIL() << "no error for outside = bvx";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(bad.string() + ":" + std::to_string(line) + ": outside"), std::string::npos) << msg;
        EXPECT_NE(msg.find("bvk"), std::string::npos) << msg;
    }
    std::filesystem::remove_all(file.parent_path());
}

}  // namespace
}  // namespace mlf
