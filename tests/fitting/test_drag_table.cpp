// Drag tables: CSV and HDF5 reading, sigma columns, and every malformed input named by row and
// column (InputError, exit status 2 at the command line).
#include <cmath>
#include <fstream>

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "fitting/drag_fit.hpp"
#include "fitting/drag_table.hpp"

namespace mlf::fitting {
namespace {

std::filesystem::path scratch(const std::string& name, const std::string& text = {}) {
    const auto dir = std::filesystem::temp_directory_path() / ("mlf_test_drag_table_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    if (!text.empty()) std::ofstream(dir / name) << text;
    return dir / name;
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

TEST(DragTable, ReadsUserCsvWithAndWithoutSigma) {
    const auto a = scratch("a.csv", "# comment\nphi,re,F_d\n0.1,1,2.5\n0.3,10,8.3\n");
    const DragData d = read_drag_table(a);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_FALSE(d.weighted());
    EXPECT_DOUBLE_EQ(d.F_d(1), 8.3);
    const auto b = scratch("b.csv", "phi,re,F_t,sigma\n0.5,1,40,2\n");
    const DragData t = read_drag_table(b, "F_t");
    EXPECT_TRUE(t.weighted());
    EXPECT_DOUBLE_EQ(t.F_d(0), 20.0);        // F_d = (1-phi) F_t
    EXPECT_DOUBLE_EQ(t.sigma_F_d(0), 1.0);
    // An mlf drag table: F_d_stderr is the sigma of F_d.
    const auto c = scratch("c.csv", "phi,re,F_d,F_t,F_d_stderr,n_cells\n0.2,5,4.5,5.625,0.05,32\n");
    EXPECT_DOUBLE_EQ(read_drag_table(c).sigma[0], 0.05);
    // ... with F_t as target, sigma(F_t) = F_d_stderr/(1-phi).
    EXPECT_DOUBLE_EQ(read_drag_table(c, "F_t").sigma[0], 0.05 / 0.8);
    // One realisation per point: stderr zero everywhere means unmeasured, the fit is unweighted.
    const auto e = scratch("e.csv", "phi,re,F_d,F_t,F_d_stderr\n0.2,5,4.5,5.625,0\n0.3,5,7,10,0\n");
    EXPECT_FALSE(read_drag_table(e).weighted());
    // An explicit sigma of zero is an error.
    EXPECT_THROW(read_drag_table(scratch("z.csv", "phi,re,F_d,sigma\n0.2,5,4.5,0\n")), InputError);
}

// Columns are read by name: an mlf drag table with its columns in another order (and an extra
// column in between) gives the same data.
TEST(DragTable, ColumnsAreReadByNameInAnyOrder) {
    const auto a = scratch("ordered.csv", "phi,re,F_d,F_t,F_d_stderr\n0.2,5,4.5,5.625,0.05\n0.3,10,7,10,0.1\n");
    const auto b = scratch("reordered.csv", "F_d_stderr,box,F_t,re,F_d,phi\n0.05,32,5.625,5,4.5,0.2\n0.1,32,10,10,7,0.3\n");
    const DragData x = read_drag_table(a), y = read_drag_table(b);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        EXPECT_DOUBLE_EQ(x.phi[i], y.phi[i]);
        EXPECT_DOUBLE_EQ(x.re[i], y.re[i]);
        EXPECT_DOUBLE_EQ(x.F_d(i), y.F_d(i));
        EXPECT_DOUBLE_EQ(x.sigma[i], y.sigma[i]);
    }
    EXPECT_DOUBLE_EQ(y.F_d(1), 7.0);
}

TEST(DragTable, ReadsHdf5) {
    const auto f = scratch("t.h5");
    {
        H5::H5File h5(f.string(), H5F_ACC_TRUNC);
        const std::vector<double> phi{0.1, 0.2}, re{1, 2}, F{2.4, 4.2};
        hsize_t n = 2;
        H5::DataSpace space(1, &n);
        for (auto [name, v] : {std::pair{"phi", &phi}, std::pair{"re", &re}, std::pair{"F_d", &F}})
            h5.createDataSet(name, H5::PredType::NATIVE_DOUBLE, space).write(v->data(), H5::PredType::NATIVE_DOUBLE);
    }
    const DragData d = read_drag_table(f);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_DOUBLE_EQ(d.F[1], 4.2);
}

TEST(DragTable, BadInputsNameRowAndColumn) {
    const auto msg = [](const std::string& name, const std::string& text, const std::string& target = "F_d") {
        return error_of([&] { read_drag_table(scratch(name, text), target); });
    };
    EXPECT_NE(msg("empty.csv", "phi,re,F_d\n").find("no data rows"), std::string::npos);
    const std::string nan = msg("nan.csv", "phi,re,F_d\n0.1,1,2\n0.2,1,nan\n");
    EXPECT_NE(nan.find("row 2"), std::string::npos) << nan;
    EXPECT_NE(nan.find("'F_d'"), std::string::npos) << nan;
    const std::string neg = msg("neg.csv", "phi,re,F_d\n0.1,1,2\n0.2,1,3\n-0.3,1,5\n");
    EXPECT_NE(neg.find("row 3"), std::string::npos) << neg;
    EXPECT_NE(neg.find("'phi'"), std::string::npos) << neg;
    EXPECT_NE(msg("re.csv", "phi,re,F_d\n0.1,-1,2\n").find("'re'"), std::string::npos);
    EXPECT_NE(msg("zero.csv", "phi,re,F_d\n0.1,1,0\n").find("must be > 0"), std::string::npos);
    EXPECT_NE(msg("sig.csv", "phi,re,F_d,sigma\n0.1,1,2,0\n").find("sigma"), std::string::npos);
    EXPECT_NE(msg("col.csv", "phi,Re,F_d\n0.1,1,2\n").find("'re'"), std::string::npos);
    EXPECT_NE(msg("ft.csv", "phi,re,F_t\n0.1,1,2\n").find("--target F_t"), std::string::npos);
    EXPECT_NE(msg("text.csv", "phi,re,F_d\n0.1,abc,2\n").find("'abc'"), std::string::npos);
    EXPECT_NE(error_of([] { read_drag_table("/nonexistent.csv"); }).find("does not exist"), std::string::npos);
    EXPECT_NE(msg("bad.h5", "not hdf5").find("HDF5"), std::string::npos);
}

TEST(FitSetup, BadParametersAndExpressions) {
    EXPECT_NE(error_of([] { parse_parameter_option("a"); }).find("no initial value"), std::string::npos);
    EXPECT_NE(error_of([] { parse_parameter_option("a="); }).find("no initial value"), std::string::npos);
    EXPECT_NE(error_of([] { parse_parameter_option("a=x"); }).find("not a finite number"), std::string::npos);
    EXPECT_NE(error_of([] { parse_parameter_option("a=1:2:0"); }).find("above upper"), std::string::npos);
    EXPECT_NE(error_of([] { parse_parameter_option("a=5:0:1"); }).find("outside its bounds"), std::string::npos);
    const FitParameter p = parse_parameter_option("a=1:0:");
    EXPECT_EQ(p.lower, 0.0);
    EXPECT_TRUE(std::isinf(p.upper));
    const std::string unknown = error_of([] { make_fit_setup("", "a*phi + bogus*re", {"a=1"}, {}); });
    EXPECT_NE(unknown.find("unknown symbol 'bogus'"), std::string::npos) << unknown;
    EXPECT_NE(error_of([] { make_fit_setup("", "a*phi", {"a=1", "b=2"}, {}); }).find("does not appear"), std::string::npos);
    EXPECT_NE(error_of([] { make_fit_setup("", "a*phi+", {"a=1"}, {}); }).find("syntax error"), std::string::npos);
    EXPECT_NE(error_of([] { make_fit_setup("", "a*phi", {}, {}); }).find("--param"), std::string::npos);
    EXPECT_NE(error_of([] { make_fit_setup("bvk_lik", "", {}, {}); }).find("bvk_like"), std::string::npos);
    EXPECT_NE(error_of([] { make_fit_setup("bvk_like", "", {"zz=1"}, {}); }).find("no parameter 'zz'"), std::string::npos);
    EXPECT_NE(error_of([] { make_fit_setup("bvk_like", "", {}, {"a_carmen"}); }).find("a_carman"), std::string::npos);
    // Built-in form: --param frees the parameter unless --free says otherwise.
    const DragFitSetup s = make_fit_setup("bvk_like", "", {"p_re=0.3:0.1:0.6"}, {});
    EXPECT_TRUE(s.parameters[5].free);
    EXPECT_DOUBLE_EQ(s.parameters[5].initial, 0.3);
    EXPECT_TRUE(s.parameters[0].free);
    EXPECT_FALSE(s.parameters[6].free);
    // Too few points for the free parameters.
    DragData d;
    d.source = "tiny";
    d.phi = {0.1, 0.2};
    d.re = {1, 1};
    d.F = {2, 4};
    EXPECT_NE(error_of([&] { fit_drag(d, make_fit_setup("bvk_like", "", {}, {})); }).find("cannot determine"),
              std::string::npos);
}

}  // namespace
}  // namespace mlf::fitting

namespace mlf::fitting {
namespace {

// The standard error and the discretisation error of a row both enter its weight:
// σ² = stderr² + disc², from the target's own columns or, for F_t, from F_d's divided by 1−φ.
TEST(DragTable, StandardAndDiscretisationErrorsCombine) {
    const auto both = scratch("both.csv", "phi,re,F_d,F_d_stderr,F_d_disc\n0.2,5,4.5,0.03,0.04\n0.3,5,7,0,0.5\n");
    const DragData d = read_drag_table(both);
    ASSERT_TRUE(d.weighted());
    EXPECT_DOUBLE_EQ(d.sigma[0], 0.05);  // hypot(0.03, 0.04)
    EXPECT_DOUBLE_EQ(d.sigma[1], 0.5);   // one realisation, a resolution pair
    const auto disc = scratch("disc.csv", "phi,re,F_d,F_t,F_d_disc\n0.2,5,4.5,5.625,0.1\n");
    EXPECT_DOUBLE_EQ(read_drag_table(disc).sigma[0], 0.1);
    EXPECT_DOUBLE_EQ(read_drag_table(disc, "F_t").sigma[0], 0.1 / 0.8);
    // No error column at all: unweighted (and logged), still fitted.
    const auto none = scratch("none.csv", "phi,re,F_d\n0.2,5,4.5\n0.3,5,7\n");
    EXPECT_FALSE(read_drag_table(none).weighted());
    // Some rows with an error, one without: refused, naming the row.
    const auto part = scratch("part.csv", "phi,re,F_d,F_d_stderr,F_d_disc\n0.2,5,4.5,0.03,0\n0.3,5,7,0,0\n");
    const std::string pm = error_of([&] { read_drag_table(part); });
    EXPECT_NE(pm.find("row 2"), std::string::npos) << pm;
    const auto neg = scratch("negdisc.csv", "phi,re,F_d,F_d_disc\n0.2,5,4.5,-0.1\n");
    const std::string msg = error_of([&] { read_drag_table(neg); });
    EXPECT_NE(msg.find("F_d_disc"), std::string::npos) << msg;
    EXPECT_NE(msg.find("row 1"), std::string::npos) << msg;
}

// A constant fitted to three rows is their weighted mean Σ(y/σ²)/Σ(1/σ²), with variance 1/Σ(1/σ²)
// (known σ, no rescaling): y = 1, 2, 4 with σ² = 0.1² + 0, 0.3² + 0.4², 0 + 1² → 112/105, 1/105.
TEST(DragTable, CombinedErrorsWeightTheFit) {
    const auto t = scratch("mean.csv", "phi,re,F_d,F_d_stderr,F_d_disc\n0.2,5,1,0.1,0\n0.3,5,2,0.3,0.4\n0.4,5,4,0,1\n");
    DragFitSetup setup = make_fit_setup("", "a + 0*phi", {"a=1"}, {});
    setup.folds = 0;
    const DragFitResult r = fit_drag(read_drag_table(t), setup);
    ASSERT_TRUE(r.weighted);
    EXPECT_NEAR(r.free_values[0], 112.0 / 105.0, 1e-8);
    ASSERT_TRUE(r.covariance_ok);
    EXPECT_NEAR(r.standard_errors[0], std::sqrt(1.0 / 105.0), 1e-8);
    // Unweighted (no error columns): relative residuals; the minimiser of Σ((a − y)/y)² is
    // Σ(1/y)/Σ(1/y²) = (1 + 1/2 + 1/4)/(1 + 1/4 + 1/16).
    const auto u = scratch("mean_u.csv", "phi,re,F_d\n0.2,5,1\n0.3,5,2\n0.4,5,4\n");
    const DragFitResult ru = fit_drag(read_drag_table(u), setup);
    EXPECT_FALSE(ru.weighted);
    EXPECT_NEAR(ru.free_values[0], 1.75 / 1.3125, 1e-8);
}

}  // namespace
}  // namespace mlf::fitting
