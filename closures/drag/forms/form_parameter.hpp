#pragma once
// What a parametric drag form declares about itself: its parameters with the published values
// they start from, and which of them a fit frees by default. The forms themselves
// (koch_hill_like.hpp, bvk_like.hpp, tenneti_like.hpp) are templated on the scalar so the same
// source runs with double in the solvers and with ceres::Jet in the fits.
#include <string_view>

namespace mlf::drag {

struct FormParameter {
    std::string_view name;
    double published;  // the value of the published law: the fit's default starting point
    std::string_view meaning;
};

}  // namespace mlf::drag
