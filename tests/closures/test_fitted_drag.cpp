// Fitted drag laws as closures objects: the parametric forms at their published coefficients are
// the published laws, expression laws evaluate like the same formula in C++, law files round-trip
// and are read strictly, and make_drag_law("fitted:PATH") flags extrapolation outside the data.
#include <fstream>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "closures/drag_law.hpp"
#include "core/errors.hpp"

namespace mlf {
namespace {

std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("mlf_test_fitted_drag_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir / name;
}

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

drag::FittedLawSpec published(const drag::DragFormVariant& form) {
    drag::FittedLawSpec s;
    s.form = drag::form_name(form);
    for (const auto& p : drag::form_parameters(form)) {
        s.names.emplace_back(p.name);
        s.values.push_back(p.published);
    }
    s.free = {s.names[0]};
    s.covariance = {0.01};
    s.phi_min = 0.1, s.phi_max = 0.5, s.re_min = 1, s.re_max = 300;
    return s;
}

const double kPhi[] = {0.05, 0.1, 0.2, 0.3, 0.39, 0.4, 0.5, 0.6};
const double kRe[] = {0.0, 0.5, 1.0, 10.0, 100.0, 300.0, 1000.0};

// At their published values the forms reproduce the library's laws (which test_drag_laws checks
// against docs/physics/drag.md §2.12) to rounding.
TEST(FittedDrag, FormsAtPublishedValuesAreThePublishedLaws) {
    const drag::FittedDrag bvk(published(drag::BvkLike{}));
    const drag::FittedDrag tenneti(published(drag::TennetiLike{}));
    const drag::FittedDrag koch_hill(published(drag::KochHillLike{}));
    for (double phi : kPhi)
        for (double re : kRe) {
            EXPECT_NEAR(bvk.F_d(phi, re), drag::Bvk{}.F_d(phi, re), 1e-12 * drag::Bvk{}.F_d(phi, re)) << phi << " " << re;
            EXPECT_NEAR(tenneti.F_d(phi, re), drag::Tenneti{}.F_d(phi, re), 1e-12 * drag::Tenneti{}.F_d(phi, re));
            EXPECT_NEAR(koch_hill.F_d(phi, re), drag::KochHill{}.F_d(phi, re), 1e-12 * drag::KochHill{}.F_d(phi, re));
        }
    // One docs/physics/drag.md §2.12 value directly: BVK at phi = 0.3, Re = 100 is 19.69.
    EXPECT_NEAR(bvk.F_d(0.3, 100.0), 19.69, 0.005);
}

TEST(FittedDrag, ExpressionLawEvaluatesLikeTheFormula) {
    drag::FittedLawSpec s;
    s.form = "expression";
    s.expression = "a*phi/(1-phi)^2 + (1-phi)^2*(1+b*sqrt(phi))";
    s.names = {"a", "b"};
    s.values = {10.0, 1.5};
    s.phi_max = 0.6;
    s.re_max = 1;
    const drag::FittedDrag law(s);
    for (double phi : kPhi) EXPECT_NEAR(law.F_d(phi, 3.0), drag::VanDerHoef{}.F_d(phi, 3.0), 1e-12);
    // convention F_t: the law converts with F_d = (1-phi) F_t.
    s.convention = "F_t";
    s.expression = "(a*phi/(1-phi)^2 + (1-phi)^2*(1+b*sqrt(phi)))/(1-phi)";
    const drag::FittedDrag total(s);
    EXPECT_NEAR(total.F_d(0.3, 1.0), drag::VanDerHoef{}.F_d(0.3, 1.0), 1e-12);
}

TEST(FittedDrag, JetDerivativesOfFormAndExpression) {
    using J = ceres::Jet<double, 2>;
    const drag::FittedDrag bvk(published(drag::BvkLike{}));
    drag::FittedLawSpec s = published(drag::BvkLike{});
    s.form = "expression";
    s.expression = "a_carman*phi/(1-phi)^2 + (1-phi)^2*(1+b_sqrt*sqrt(phi)) + c_inertia*re/(24*(1-phi)^2)*"
                   "(1/(1-phi) + d_phi*phi*(1-phi) + e_re*re^(-p_re))/(1 + 10^(h_phi*phi)*re^(-(1+k_phi*phi)/2))";
    const drag::FittedDrag expr(s);
    const double phi = 0.3, re = 20.0, h = 1e-6;
    const J jp(phi, 0), jr(re, 1);
    const J a = bvk.F_d(jp, jr), b = expr.F_d(jp, jr);
    const double dphi = (drag::Bvk{}.F_d(phi + h, re) - drag::Bvk{}.F_d(phi - h, re)) / (2 * h);
    const double dre = (drag::Bvk{}.F_d(phi, re + h) - drag::Bvk{}.F_d(phi, re - h)) / (2 * h);
    EXPECT_NEAR(a.a, drag::Bvk{}.F_d(phi, re), 1e-12);
    EXPECT_NEAR(a.v[0], dphi, 1e-6 * std::abs(dphi));
    EXPECT_NEAR(a.v[1], dre, 1e-6 * std::abs(dre));
    EXPECT_NEAR(b.a, a.a, 1e-10 * a.a);
    EXPECT_NEAR(b.v[0], a.v[0], 1e-5 * std::abs(a.v[0]));
    EXPECT_NEAR(b.v[1], a.v[1], 1e-5 * std::abs(a.v[1]));
}

TEST(FittedDrag, LawFileRoundTripAndNamedUse) {
    auto s = published(drag::BvkLike{});
    s.values[0] = 9.5;
    s.source = "somewhere.csv";
    s.n_points = 36;
    const auto file = scratch("bvk_law.toml");
    drag::write_fitted_law(file, s, "test law");
    const auto back = drag::read_fitted_law(file);
    EXPECT_EQ(back.form, "bvk_like");
    EXPECT_EQ(back.values, s.values);  // 17 significant digits: exact
    EXPECT_EQ(back.covariance, s.covariance);
    EXPECT_EQ(back.n_points, 36);
    const DragLaw law = make_drag_law("fitted:" + file.string());
    EXPECT_EQ(law.info().name, "fitted:" + file.string());
    EXPECT_NEAR(law.F_d(0.3, 10.0), drag::FittedDrag(s).F_d(0.3, 10.0), 1e-14);
    EXPECT_FALSE(law.extrapolated(0.3, 10.0));
    EXPECT_TRUE(law.extrapolated(0.55, 10.0));  // above the data's phi_max 0.5
    EXPECT_TRUE(law.extrapolated(0.3, 500.0));  // above the data's re_max 300
    EXPECT_TRUE(law.extrapolated(0.3, 0.5));
    // The variant holds the fitted law: hot loops visit it like any other.
    EXPECT_NEAR(law.visit([](const auto& l) { return l.F_d(0.2, 5.0); }), law.F_d(0.2, 5.0), 0.0);
}

void expect_input_error(const std::string& text, const std::vector<std::string>& fragments) {
    const auto file = scratch("bad_law.toml");
    write(file, text);
    try {
        drag::read_fitted_law(file);
        FAIL() << "no error for:\n" << text;
    } catch (const InputError& e) {
        const std::string msg = e.what();
        for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << msg << "\n lacks: " << f;
    }
}

const std::string kGood = "format_version = 1\nform = \"bvk_like\"\nfree = [\"a_carman\"]\ncovariance = [0.01]\n"
                          "[parameters]\na_carman = 10\nb_sqrt = 1.5\nc_inertia = 0.413\nd_phi = 3\ne_re = 8.4\n"
                          "p_re = 0.343\nh_phi = 3\nk_phi = 4\n"
                          "[range]\nphi_min = 0.1\nphi_max = 0.6\nre_min = 1\nre_max = 300\n";

TEST(FittedDrag, StrictReading) {
    {
        const auto f = scratch("good.toml");
        write(f, kGood);
        EXPECT_NO_THROW(drag::read_fitted_law(f));
    }
    expect_input_error(kGood + "colour = 3\n", {"bad_law.toml", "colour"});  // unknown key in [range]
    expect_input_error("format_version = 1\nform = \"bvk_lke\"\n[parameters]\na = 1\n[range]\nphi_min = 0.1\n"
                       "phi_max = 0.6\nre_min = 1\nre_max = 300\n",
                       {"bvk_lke", "bvk_like"});  // unknown form, with the suggestion
    std::string missing = kGood;
    missing.replace(missing.find("b_sqrt = 1.5\n"), 13, "");
    expect_input_error(missing, {"b_sqrt"});
    std::string extra = kGood;
    extra.replace(extra.find("b_sqrt = 1.5\n"), 13, "b_sqrt = 1.5\nb_sqr = 2\n");
    expect_input_error(extra, {"b_sqr", ":"});  // names file:line
    std::string cov = kGood;
    cov.replace(cov.find("[0.01]"), 6, "[0.01, 0.2]");
    expect_input_error(cov, {"covariance", "len(free)^2"});
    std::string range = kGood;
    range.replace(range.find("re_max = 300\n"), 13, "");
    expect_input_error(range, {"re_max"});
    expect_input_error("format_version = 1\nform = \"expression\"\nexpression = \"a*phi + q\"\n[parameters]\na = 1\n"
                       "[range]\nphi_min = 0.1\nphi_max = 0.6\nre_min = 1\nre_max = 300\n",
                       {"q", "unknown", "a*phi + q"});
    EXPECT_THROW(make_drag_law("fitted:/nonexistent/law.toml"), InputError);
    EXPECT_THROW(make_drag_law("fitted:"), InputError);
}

}  // namespace
}  // namespace mlf
