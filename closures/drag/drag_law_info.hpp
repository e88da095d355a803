#pragma once
// What every drag law declares about itself: name, one-line description, native convention,
// validity range in (φ, Re) and the reference. The closure interface is docs/physics/conventions.md §1:
// F_d(φ, Re), drag only, superficial slip, Re = ρ_g d U_s / μ_g.
#include <string_view>

namespace mlf::drag {

struct DragLawInfo {
    std::string_view name;
    std::string_view description;
    std::string_view convention;  // the law's native convention, converted inside its file
    std::string_view reference;
    double phi_min, phi_max;  // solid fraction range of the data the law was fitted to
    double re_min, re_max;    // project Re range
};

}  // namespace mlf::drag
