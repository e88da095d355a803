#pragma once
// KTGF closure files: the TOML file in which the fitting module hands a fitted closure set to the
// two-fluid model (docs/design.md §2: "fitted:PATH"). Layout:
//
//   [ktgf]
//   format_version = 1
//   rdf = "carnahan_starling"        # model names, as in `ktgf_registries()`
//   viscosity = "gidaspow"
//   conductivity = "gidaspow"
//   dissipation = "lun"
//   friction = "schaeffer"
//   slip_production = false
//   [ktgf.coefficients]
//   e = 0.9                          # restitution coefficient
//   c_p = 1.0                        # prefactors of p_s, mu_s, lambda_s, kappa_s, gamma_s
//   c_mu = 1.0
//   c_lambda = 1.0
//   c_kappa = 1.0
//   c_gamma = 1.0
//   phi_c = 0.6                      # viscosity = "chialvo_sundaresan" only: its jamming fraction
//   [ktgf.fitted_for]                # optional: what a fit was made for (written by the fit)
//   phi_min = 0.1                    # solids-fraction range of the DEM scenes fitted
//   phi_max = 0.4
//   diameter = 0.001                 # m, the particles of the DEM scenes
//   density = 2500                   # kg/m³
//   e = 0.97                         # their input normal restitution
//   friction = 0.1                   # their Coulomb friction
//   [ktgf.meta]                      # free text/number metadata (source run, fit residual, ...)
//
// Reading is strict: an unknown key, a wrong type, an unknown model name or a coefficient out of
// range throws InputError naming the file, line and key; so does a missing [ktgf] or
// [ktgf.coefficients] table, model name or coefficient (a closure file names all of them; nothing
// falls back to a default), or a [ktgf.fitted_for] without one of its keys. Only format_version,
// slip_production (false), [ktgf.fitted_for] and [ktgf.meta] may be left out.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "closures/ktgf/ktgf_set.hpp"

namespace mlf::ktgf {

struct KtgfFitRange {
    double phi_min = 0, phi_max = 0;       // solids fractions of the fitted scenes
    double diameter = 0, density = 0;      // m, kg/m³
    double e = 0, friction = 0;            // input normal restitution, Coulomb μ
};

struct KtgfClosureFile {
    KtgfModelNames names;
    KtgfCoefficients coefficients;
    bool slip_production = false;
    std::optional<KtgfFitRange> fitted_for;
    std::map<std::string, std::string> meta;
};

std::string to_toml(const KtgfClosureFile& file);
// Writes atomically (core/atomic_file.hpp).
void write_ktgf_closure_file(const std::filesystem::path& path, const KtgfClosureFile& file);
KtgfClosureFile parse_ktgf_closure_file(const std::string& text, const std::string& source_name);
KtgfClosureFile read_ktgf_closure_file(const std::filesystem::path& path);
// The closure set the file describes (names resolved, coefficients checked).
KtgfSet make_ktgf_set(const KtgfClosureFile& file);

}  // namespace mlf::ktgf
