#pragma once
// Polydisperse correction of van der Hoef et al. (2005) / Beetstra et al. (2007): the drag on
// class i of a mixture relative to the monodisperse law at the mixture's φ and mean Re,
//   F_i = F(φ, ⟨Re⟩) · [(1−φ) y_i + φ y_i² + 0.064 (1−φ) y_i³],   y_i = d_i / ⟨d⟩,
// with ⟨d⟩ the Sauter mean 1 / Σ_j (φ_j/φ)/d_j. At y = 1 the factor is 1 + 0.064(1−φ): MFiX
// follows the Beetstra 2007 erratum, drops the y³ term for phase 1 and applies the factor in
// Model B. We give the published factor, with the y³ term switchable, and leave the per-class
// normalisation to the caller (docs/physics/drag.md §2.11, to be verified against the paper).
// Reference: Beetstra, van der Hoef & Kuipers, AIChE J. 53:489 (2007).
#include <vector>

namespace mlf::drag {

template <class T>
T polydisperse_factor(const T& phi, const T& y, bool include_cubic_term = true) {
    const T eps = 1.0 - phi;
    T f = eps * y + phi * y * y;
    if (include_cubic_term) f += 0.064 * eps * y * y * y;
    return f;
}

// Sauter mean diameter of classes with solid fractions phi_i and diameters d_i.
inline double sauter_mean_diameter(const std::vector<double>& phi_i, const std::vector<double>& d_i) {
    double phi = 0, s = 0;
    for (double p : phi_i) phi += p;
    for (std::size_t i = 0; i < phi_i.size(); ++i) s += (phi_i[i] / phi) / d_i[i];
    return 1.0 / s;
}

}  // namespace mlf::drag
