#pragma once
// A contact model composed LAMMPS-style from one family of each kind, chosen by name:
//
//   normal      "linear" (normal_linear.hpp), "hertz" (normal_hertz.hpp)
//   tangential  "coulomb" (tangential_coulomb.hpp), "none" (tangential_none.hpp)
//   rolling     "none" (rolling_none.hpp), "constant" (rolling_constant.hpp)
//   cohesion    "none" (cohesion_none.hpp), "van_der_waals" (cohesion_van_der_waals.hpp)
//
// The names are looked up once (dpm/contact/families.hpp) and turn into one alternative of
// ContactModelVariant, a ContactModel<Normal, Tangential, Rolling, Cohesion> of concrete family
// types. The DEM engine std::visit's the variant once per force evaluation and runs a pair loop
// compiled for that model: no virtual call and no branch on the model per pair. A new family is
// one header with the member functions of its kind, one registry entry and one variant case.
#include <string>
#include <variant>

#include "dpm/contact/cohesion_none.hpp"
#include "dpm/contact/cohesion_van_der_waals.hpp"
#include "dpm/contact/normal_hertz.hpp"
#include "dpm/contact/normal_linear.hpp"
#include "dpm/contact/rolling_constant.hpp"
#include "dpm/contact/rolling_none.hpp"
#include "dpm/contact/tangential_coulomb.hpp"
#include "dpm/contact/tangential_none.hpp"

namespace mlf::dpm {

enum class NormalKind { Linear, Hertz };
enum class TangentialKind { Coulomb, None };
enum class RollingKind { None, Constant };
enum class CohesionKind { None, VanDerWaals };

// The names as a case file gives them ([dpm.contact], [ktgf]).
struct ContactModelNames {
    std::string normal = "linear", tangential = "coulomb", rolling = "none", cohesion = "none";
};

// The resolved choice; `clip` is the force-based contact end (dpm/contact_model.hpp).
struct ContactFamilies {
    NormalKind normal = NormalKind::Linear;
    TangentialKind tangential = TangentialKind::Coulomb;
    RollingKind rolling = RollingKind::None;
    CohesionKind cohesion = CohesionKind::None;
    bool clip = false;
};

template <class N, class T, class R, class C>
struct ContactModel {
    using Normal = N;
    using Tangential = T;
    using Rolling = R;
    using Cohesion = C;
};

// Every composition, both contact ends.
using ContactModelVariant = std::variant<
    ContactModel<NormalLinear<false>, TangentialCoulomb, RollingNone, CohesionNone>,
    ContactModel<NormalLinear<false>, TangentialCoulomb, RollingNone, CohesionVanDerWaals>,
    ContactModel<NormalLinear<false>, TangentialCoulomb, RollingConstant, CohesionNone>,
    ContactModel<NormalLinear<false>, TangentialCoulomb, RollingConstant, CohesionVanDerWaals>,
    ContactModel<NormalLinear<false>, TangentialNone, RollingNone, CohesionNone>,
    ContactModel<NormalLinear<false>, TangentialNone, RollingNone, CohesionVanDerWaals>,
    ContactModel<NormalLinear<false>, TangentialNone, RollingConstant, CohesionNone>,
    ContactModel<NormalLinear<false>, TangentialNone, RollingConstant, CohesionVanDerWaals>,
    ContactModel<NormalHertz<false>, TangentialCoulomb, RollingNone, CohesionNone>,
    ContactModel<NormalHertz<false>, TangentialCoulomb, RollingNone, CohesionVanDerWaals>,
    ContactModel<NormalHertz<false>, TangentialCoulomb, RollingConstant, CohesionNone>,
    ContactModel<NormalHertz<false>, TangentialCoulomb, RollingConstant, CohesionVanDerWaals>,
    ContactModel<NormalHertz<false>, TangentialNone, RollingNone, CohesionNone>,
    ContactModel<NormalHertz<false>, TangentialNone, RollingNone, CohesionVanDerWaals>,
    ContactModel<NormalHertz<false>, TangentialNone, RollingConstant, CohesionNone>,
    ContactModel<NormalHertz<false>, TangentialNone, RollingConstant, CohesionVanDerWaals>,
    ContactModel<NormalLinear<true>, TangentialCoulomb, RollingNone, CohesionNone>,
    ContactModel<NormalLinear<true>, TangentialCoulomb, RollingNone, CohesionVanDerWaals>,
    ContactModel<NormalLinear<true>, TangentialCoulomb, RollingConstant, CohesionNone>,
    ContactModel<NormalLinear<true>, TangentialCoulomb, RollingConstant, CohesionVanDerWaals>,
    ContactModel<NormalLinear<true>, TangentialNone, RollingNone, CohesionNone>,
    ContactModel<NormalLinear<true>, TangentialNone, RollingNone, CohesionVanDerWaals>,
    ContactModel<NormalLinear<true>, TangentialNone, RollingConstant, CohesionNone>,
    ContactModel<NormalLinear<true>, TangentialNone, RollingConstant, CohesionVanDerWaals>,
    ContactModel<NormalHertz<true>, TangentialCoulomb, RollingNone, CohesionNone>,
    ContactModel<NormalHertz<true>, TangentialCoulomb, RollingNone, CohesionVanDerWaals>,
    ContactModel<NormalHertz<true>, TangentialCoulomb, RollingConstant, CohesionNone>,
    ContactModel<NormalHertz<true>, TangentialCoulomb, RollingConstant, CohesionVanDerWaals>,
    ContactModel<NormalHertz<true>, TangentialNone, RollingNone, CohesionNone>,
    ContactModel<NormalHertz<true>, TangentialNone, RollingNone, CohesionVanDerWaals>,
    ContactModel<NormalHertz<true>, TangentialNone, RollingConstant, CohesionNone>,
    ContactModel<NormalHertz<true>, TangentialNone, RollingConstant, CohesionVanDerWaals>>;

// The concrete model of a resolved choice (dpm/contact/families.cpp).
ContactModelVariant make_contact_model(const ContactFamilies& f);

}  // namespace mlf::dpm
