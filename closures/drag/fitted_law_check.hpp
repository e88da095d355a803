#pragma once
// A fitted drag law must give a finite, positive F_d over the (φ, Re) range of the data it was
// fitted to: a law that is negative or NaN there (too flexible a form fitted without bounds, a
// hand-edited parameter) would make a solver push the particles the wrong way and fail later with
// advice that does not name the cause. Checked when the law is loaded, on a grid of 33 × 33
// points (φ linear, Re logarithmic; Re = 0 alone for Stokes-flow data).
#include <string>

#include "closures/drag/fitted_drag.hpp"

namespace mlf::drag {

// Throws InputError naming `source` and the first bad (φ, Re) with its value.
void check_fitted_law_values(const FittedDrag& law, const std::string& source);

}  // namespace mlf::drag
