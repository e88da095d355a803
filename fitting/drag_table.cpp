#include "fitting/drag_table.hpp"

#include <algorithm>
#include <cmath>

#include <H5Cpp.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf::fitting {

double DragData::sigma_F_d(std::size_t i) const {
    if (sigma.empty()) return 0.0;
    return target == "F_t" ? (1.0 - phi[i]) * sigma[i] : sigma[i];
}

namespace {
// σ² = stderr² + disc² of the target column, from whichever of the two the table has (F_d columns
// for an F_t target: σ(F_t) = σ(F_d)/(1−φ)). An mlf drag table from runs with one realisation
// each has F_d_stderr = 0 everywhere: where every σ is zero nothing was measured, so the fit is
// unweighted (an explicit `sigma` column of zeros stays an error).
template <class Column>
void combine_errors(DragData& d, const std::string& target, Column&& column) {
    const std::string other = target == "F_d" ? "F_t" : "F_d";
    std::vector<std::string> used;
    for (const std::string suffix : {"_stderr", "_disc"}) {
        std::vector<double> v;
        std::string name = target + suffix;
        if (!column(name, v) && target == "F_t" && column(other + suffix, v)) {
            name = other + suffix;
            for (std::size_t i = 0; i < v.size() && i < d.phi.size(); ++i) v[i] /= 1.0 - d.phi[i];
        }
        if (v.empty()) continue;
        if (v.size() != d.phi.size()) throw InputError(fmt::format("{}: the columns differ in length", d.source));
        if (d.sigma.empty()) d.sigma.assign(v.size(), 0.0);
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (!std::isfinite(v[i]) || v[i] < 0.0)
                throw InputError(fmt::format("{}: row {}, column '{}': {} must be a finite number >= 0", d.source, i + 1,
                                             name, v[i]));
            d.sigma[i] = std::hypot(d.sigma[i], v[i]);
        }
        used.push_back(name);
    }
    if (used.empty()) {
        spdlog::info("{}: no sigma, {}_stderr or {}_disc column; fitting unweighted, with relative residuals",
                     d.source, target, target);
    } else if (std::all_of(d.sigma.begin(), d.sigma.end(), [](double x) { return x == 0.0; })) {
        spdlog::info("{}: {} zero everywhere (one realisation per point, no resolution pair); fitting unweighted, "
                     "with relative residuals",
                     d.source, join(used, " and "));
        d.sigma.clear();
    } else {
        for (std::size_t i = 0; i < d.sigma.size(); ++i)
            if (d.sigma[i] == 0.0)
                throw InputError(fmt::format("{}: row {}: {} zero while other rows have an error; a weighted fit needs "
                                             "a sigma on every row (measure it, or drop the error columns to fit "
                                             "unweighted)",
                                             d.source, i + 1, join(used, " and ")));
        spdlog::info("{}: weights 1/sigma^2 with sigma^2 = {}", d.source,
                     used.size() == 2 ? used[0] + "^2 + " + used[1] + "^2" : used[0] + "^2");
    }
}

DragData from_csv(const std::filesystem::path& file, const std::string& target) {
    const CsvTable t = read_csv(file);
    const std::string src = file.string();
    DragData d;
    d.target = target;
    d.source = src;
    if (t.rows.empty()) throw InputError(fmt::format("{}: the table has a header but no data rows", src));
    for (const char* col : {"phi", "re"})
        if (!t.has_column(col))
            throw InputError(fmt::format("{}: no column '{}'{}; a drag table needs phi, re and {} (columns: {})", src,
                                         col, did_you_mean(col, t.columns), target, join(t.columns, ", ")));
    if (!t.has_column(target)) {
        const std::string other = target == "F_d" ? "F_t" : "F_d";
        throw InputError(fmt::format("{}: no column '{}' to fit{}; columns: {}", src, target,
                                     t.has_column(other) ? fmt::format(" (it has {}: use --target {})", other, other)
                                                         : std::string(),
                                     join(t.columns, ", ")));
    }
    d.phi = t.numbers("phi", src);
    d.re = t.numbers("re", src);
    d.F = t.numbers(target, src);
    if (t.has_column("sigma")) {
        d.sigma = t.numbers("sigma", src);
    } else {
        combine_errors(d, target, [&](const std::string& name, std::vector<double>& v) {
            if (!t.has_column(name)) return false;
            v = t.numbers(name, src);
            return true;
        });
    }
    return d;
}

std::vector<double> read_dataset(const H5::Group& g, const std::string& name, const std::string& src) {
    H5::DataSet ds = g.openDataSet(name);
    H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 1)
        throw InputError(fmt::format("{}: dataset '{}' must be one-dimensional", src, name));
    hsize_t n = 0;
    space.getSimpleExtentDims(&n);
    std::vector<double> out(n);
    if (n > 0) ds.read(out.data(), H5::PredType::NATIVE_DOUBLE);
    return out;
}

DragData from_hdf5(const std::filesystem::path& file, const std::string& target) {
    const std::string src = file.string();
    DragData d;
    d.target = target;
    d.source = src;
    try {
        H5::Exception::dontPrint();
        H5::H5File h5(src, H5F_ACC_RDONLY);
        H5::Group g = h5.nameExists("table") ? h5.openGroup("table") : h5.openGroup("/");
        for (const std::string& col : {std::string("phi"), std::string("re"), target})
            if (!g.nameExists(col))
                throw InputError(fmt::format("{}: no dataset '{}' (a drag table needs phi, re and {})", src, col, target));
        d.phi = read_dataset(g, "phi", src);
        d.re = read_dataset(g, "re", src);
        d.F = read_dataset(g, target, src);
        if (g.nameExists("sigma")) {
            d.sigma = read_dataset(g, "sigma", src);
        } else {
            if (d.re.size() != d.phi.size()) throw InputError(fmt::format("{}: the columns differ in length", src));
            combine_errors(d, target, [&](const std::string& name, std::vector<double>& v) {
                if (!g.nameExists(name)) return false;
                v = read_dataset(g, name, src);
                return true;
            });
        }
    } catch (const H5::Exception& e) {
        throw InputError(fmt::format("{}: cannot read the HDF5 drag table: {}", src, e.getDetailMsg()));
    }
    if (d.phi.empty()) throw InputError(fmt::format("{}: the table has no data rows", src));
    if (d.re.size() != d.phi.size() || d.F.size() != d.phi.size() || (!d.sigma.empty() && d.sigma.size() != d.phi.size()))
        throw InputError(fmt::format("{}: the columns differ in length", src));
    return d;
}

void check_cell(const DragData& d, std::size_t row, const char* column, double value, bool ok, const char* rule) {
    if (!std::isfinite(value) || !ok)
        throw InputError(fmt::format("{}: row {}, column '{}': {} {}", d.source, row + 1, column, value, rule));
}
}  // namespace

void validate_drag_data(const DragData& d) {
    if (d.target != "F_d" && d.target != "F_t")
        throw InputError(fmt::format("fit target '{}': use F_d (drag only) or F_t (total force)", d.target));
    if (d.size() == 0) throw InputError(fmt::format("{}: the table has no data rows", d.source));
    const std::string sigma_name = d.target + " sigma";
    for (std::size_t i = 0; i < d.size(); ++i) {
        check_cell(d, i, "phi", d.phi[i], d.phi[i] > 0.0 && d.phi[i] < 1.0, "is outside (0, 1)");
        check_cell(d, i, "re", d.re[i], d.re[i] >= 0.0, "must be >= 0");
        check_cell(d, i, d.target.c_str(), d.F[i], d.F[i] > 0.0, "must be > 0");
        if (!d.sigma.empty()) check_cell(d, i, sigma_name.c_str(), d.sigma[i], d.sigma[i] > 0.0, "must be > 0");
    }
}

DragData read_drag_table(const std::filesystem::path& file, const std::string& target) {
    if (target != "F_d" && target != "F_t")
        throw InputError(fmt::format("fit target '{}': use F_d (drag only) or F_t (total force)", target));
    if (!std::filesystem::is_regular_file(file))
        throw InputError(fmt::format("drag table '{}' does not exist", file.string()));
    const auto ext = file.extension().string();
    DragData d = (ext == ".h5" || ext == ".hdf5") ? from_hdf5(file, target) : from_csv(file, target);
    validate_drag_data(d);
    return d;
}

}  // namespace mlf::fitting
