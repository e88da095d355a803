#pragma once
// Drag data to fit: an mlf drag table (`mlf lbm drag` campaigns; CSV or HDF5 with columns phi, re,
// F_d, F_t, F_d_stderr, F_t_stderr, ...) or a user's CSV with columns phi, re and F_d or F_t,
// optionally sigma (one standard deviation of the fitted column).
//
// HDF5 tables hold one 1-D dataset per column, named like the CSV columns, in the root group or
// in a group /table. The standard deviation of the target column is taken from `sigma`, else from
// the standard error `<target>_stderr` and the discretisation error `<target>_disc` (the distance
// of a row's value from its Richardson-extrapolated limit) together:
//   σ² = stderr² + disc²
// (either may be missing; F_d columns serve an F_t fit divided by 1−φ). Without any of them, or
// with all of them zero, the fit is unweighted (relative residuals), and the log says so.
//
// Every value is checked: 0 < phi < 1, re >= 0, F > 0, sigma > 0, all finite; the error names the
// file, the row and the column (core/csv.hpp does the cell check for CSV).
#include <filesystem>
#include <string>
#include <vector>

namespace mlf::fitting {

struct DragData {
    std::vector<double> phi, re, F;  // F: the target column
    std::vector<double> sigma;       // empty when the table has none
    std::string target = "F_d";      // "F_d" (drag only) or "F_t" (total force)
    std::string source;              // file name, for messages and the law file

    std::size_t size() const { return phi.size(); }
    bool weighted() const { return !sigma.empty(); }
    // F_d of row i (F_t converted with F_d = (1−φ) F_t), and its σ (0 when unweighted).
    double F_d(std::size_t i) const { return target == "F_t" ? (1.0 - phi[i]) * F[i] : F[i]; }
    double sigma_F_d(std::size_t i) const;
};

// Reads a CSV (.csv or anything not HDF5) or HDF5 (.h5/.hdf5) table. target: "F_d" or "F_t".
DragData read_drag_table(const std::filesystem::path& file, const std::string& target = "F_d");

// Checks ranges of already loaded columns; throws InputError naming source, row and column.
void validate_drag_data(const DragData& data);

}  // namespace mlf::fitting
