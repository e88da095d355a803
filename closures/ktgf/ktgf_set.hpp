#pragma once
// The KTGF closure set of the two-fluid model (docs/physics/tfm.md §5): one chosen model per quantity,
// each resolved from its name once into a std::variant, plus the coefficients a closure file may
// replace (restitution coefficient e and prefactors of p_s, μ_s, λ_s, κ_s, γ_s; 1 is the theory).
// A solver computes each closure field in its own pass: it visits the variant once per pass and
// runs a loop instantiated for the concrete model, so no cell ever dispatches.
#include <string>
#include <variant>

#include "closures/ktgf/algebraic_theta.hpp"
#include "closures/ktgf/bulk_viscosity_lun.hpp"
#include "closures/ktgf/conductivity_gidaspow.hpp"
#include "closures/ktgf/conductivity_kuipers.hpp"
#include "closures/ktgf/dissipation_jenkins_savage.hpp"
#include "closures/ktgf/dissipation_lun.hpp"
#include "closures/ktgf/friction_johnson_jackson.hpp"
#include "closures/ktgf/friction_schaeffer.hpp"
#include "closures/ktgf/g0_carnahan_starling.hpp"
#include "closures/ktgf/g0_lun_savage.hpp"
#include "closures/ktgf/g0_ma_ahmadi.hpp"
#include "closures/ktgf/gas_particle.hpp"
#include "closures/ktgf/johnson_jackson_wall.hpp"
#include "closures/ktgf/solids_pressure_lun.hpp"
#include "closures/ktgf/shear_viscosity_chialvo_sundaresan.hpp"
#include "closures/ktgf/shear_viscosity_gidaspow.hpp"
#include "closures/ktgf/shear_viscosity_kuipers.hpp"
#include "core/registry.hpp"

namespace mlf::ktgf {

using RdfVariant = std::variant<CarnahanStarling, MaAhmadi, LunSavage>;
using ViscosityVariant = std::variant<ShearViscosityGidaspow, ShearViscosityKuipers, ShearViscosityChialvoSundaresan>;
using ConductivityVariant = std::variant<ConductivityGidaspow, ConductivityKuipers>;
using DissipationVariant = std::variant<DissipationLun, DissipationJenkinsSavage>;
using FrictionVariant = std::variant<FrictionSchaeffer, FrictionJohnsonJackson, FrictionNone>;

// Coefficients replaceable from a closure file. Each prefactor multiplies the whole closure.
struct KtgfCoefficients {
    double e = 0.9;          // normal restitution coefficient, (0, 1]
    double c_p = 1.0;        // solids pressure
    double c_mu = 1.0;       // shear viscosity
    double c_lambda = 1.0;   // bulk viscosity
    double c_kappa = 1.0;    // granular conductivity
    double c_gamma = 1.0;    // collisional dissipation
    double phi_c = 0.636;    // jamming fraction of the "chialvo_sundaresan" viscosity, (0, 0.74]
};

// The model names a case or closure file chooses (defaults: the MFiX/Gidaspow set).
struct KtgfModelNames {
    std::string rdf = "carnahan_starling";
    std::string viscosity = "gidaspow";
    std::string conductivity = "gidaspow";
    std::string dissipation = "lun";
    std::string friction = "schaeffer";
};

struct KtgfSet {
    KtgfModelNames names;
    RdfVariant rdf;
    ViscosityVariant viscosity;
    ConductivityVariant conductivity;
    DissipationVariant dissipation;
    FrictionVariant friction;
    SolidsPressureLun pressure;
    BulkViscosityLun bulk;
    GasDamping damping;
    SlipProductionKochSangani slip_production;
    bool use_slip_production = false;
    KtgfCoefficients coefficients;
};

// Registries of each family; register_builtin_ktgf_models fills all five.
using RdfRegistry = Registry<RdfVariant>;
using ViscosityRegistry = Registry<ViscosityVariant>;
using ConductivityRegistry = Registry<ConductivityVariant>;
using DissipationRegistry = Registry<DissipationVariant>;
using FrictionRegistry = Registry<FrictionVariant>;

struct KtgfRegistries {
    RdfRegistry rdf{"radial distribution function"};
    ViscosityRegistry viscosity{"solids shear viscosity"};
    ConductivityRegistry conductivity{"granular conductivity"};
    DissipationRegistry dissipation{"collisional dissipation"};
    FrictionRegistry friction{"frictional stress model"};
};

void register_builtin_ktgf_models(KtgfRegistries& registries);
// The process-wide registries, filled on first use.
const KtgfRegistries& ktgf_registries();

// Resolves the names (InputError naming the family and the nearest name for an unknown one) and
// checks the coefficients (e in (0, 1], prefactors > 0).
KtgfSet make_ktgf_set(const KtgfModelNames& names, const KtgfCoefficients& coefficients);
void check_ktgf_coefficients(const KtgfCoefficients& c, const std::string& where);

}  // namespace mlf::ktgf
