#include "closures/ktgf/ktgf_set.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace mlf::ktgf {

namespace {
template <class Model>
ModelInfo model_info() {
    constexpr KtgfModelInfo i = Model::info;
    return ModelInfo{std::string(i.name), std::string(i.description), std::string(i.convention),
                     std::string(i.validity), std::string(i.reference)};
}

}  // namespace

void register_builtin_ktgf_models(KtgfRegistries& r) {
    r.rdf.add(model_info<CarnahanStarling>(), [] { return RdfVariant{CarnahanStarling{}}; });
    r.rdf.add(model_info<MaAhmadi>(), [] { return RdfVariant{MaAhmadi{}}; });
    r.rdf.add(model_info<LunSavage>(), [] { return RdfVariant{LunSavage{}}; });
    r.viscosity.add(model_info<ShearViscosityGidaspow>(), [] { return ViscosityVariant{ShearViscosityGidaspow{}}; });
    r.viscosity.add(model_info<ShearViscosityKuipers>(), [] { return ViscosityVariant{ShearViscosityKuipers{}}; });
    r.viscosity.add(model_info<ShearViscosityChialvoSundaresan>(),
                    [] { return ViscosityVariant{ShearViscosityChialvoSundaresan{}}; });
    r.conductivity.add(model_info<ConductivityGidaspow>(), [] { return ConductivityVariant{ConductivityGidaspow{}}; });
    r.conductivity.add(model_info<ConductivityKuipers>(), [] { return ConductivityVariant{ConductivityKuipers{}}; });
    r.dissipation.add(model_info<DissipationLun>(), [] { return DissipationVariant{DissipationLun{}}; });
    r.dissipation.add(model_info<DissipationJenkinsSavage>(),
                      [] { return DissipationVariant{DissipationJenkinsSavage{}}; });
    r.friction.add(model_info<FrictionSchaeffer>(), [] { return FrictionVariant{FrictionSchaeffer{}}; });
    r.friction.add(model_info<FrictionJohnsonJackson>(), [] { return FrictionVariant{FrictionJohnsonJackson{}}; });
    r.friction.add(model_info<FrictionNone>(), [] { return FrictionVariant{FrictionNone{}}; });
}

const KtgfRegistries& ktgf_registries() {
    static const KtgfRegistries registries = [] {
        KtgfRegistries r;
        register_builtin_ktgf_models(r);
        return r;
    }();
    return registries;
}

void check_ktgf_coefficients(const KtgfCoefficients& c, const std::string& where) {
    if (!(c.e > 0.0 && c.e <= 1.0))
        throw InputError(fmt::format("{}: restitution coefficient e = {} must lie in (0, 1]", where, c.e));
    const std::pair<const char*, double> prefactors[] = {
        {"c_p", c.c_p}, {"c_mu", c.c_mu}, {"c_lambda", c.c_lambda}, {"c_kappa", c.c_kappa}, {"c_gamma", c.c_gamma}};
    for (const auto& [name, value] : prefactors)
        if (!(std::isfinite(value) && value > 0.0))
            throw InputError(fmt::format("{}: prefactor {} = {} must be a finite number > 0", where, name, value));
    if (!(c.phi_c > 0.0 && c.phi_c <= 0.74))
        throw InputError(fmt::format("{}: jamming fraction phi_c = {} must lie in (0, 0.74]", where, c.phi_c));
}

KtgfSet make_ktgf_set(const KtgfModelNames& names, const KtgfCoefficients& coefficients) {
    check_ktgf_coefficients(coefficients, "KTGF closure set");
    const KtgfRegistries& r = ktgf_registries();
    KtgfSet set{names,
                r.rdf.create(names.rdf),
                r.viscosity.create(names.viscosity),
                r.conductivity.create(names.conductivity),
                r.dissipation.create(names.dissipation),
                r.friction.create(names.friction),
                {}, {}, {}, {}, false, coefficients};
    if (auto* cs = std::get_if<ShearViscosityChialvoSundaresan>(&set.viscosity)) cs->phi_c = coefficients.phi_c;
    return set;
}

}  // namespace mlf::ktgf
