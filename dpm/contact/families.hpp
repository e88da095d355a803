#pragma once
// The registries of contact-family names (core/registry.hpp): name → kind, with the description
// and reference a user chooses by (`mlf` lists them in case-file errors as did-you-mean).
#include <string>
#include <vector>

#include "core/case_binding.hpp"
#include "core/registry.hpp"
#include "dpm/contact/model.hpp"

namespace mlf::dpm {

const Registry<NormalKind>& normal_families();
const Registry<TangentialKind>& tangential_families();
const Registry<RollingKind>& rolling_families();
const Registry<CohesionKind>& cohesion_families();

// Looks every name up (InputError with did-you-mean for an unknown one).
ContactFamilies resolve_contact_families(const ContactModelNames& names, bool clip);
std::string to_string(NormalKind k);

// The case keys of the model choice, shared by [dpm.contact] and [ktgf]: normal, tangential,
// rolling, cohesion (choices from the registries: file:line and did-you-mean on a misspelling)
// into `names`, and S's youngs_modulus, poisson_ratio, impact_speed (normal "hertz") and
// rolling_friction (rolling "constant").
template <class S>
void bind_contact_family_keys(TableBinding<S>& b, ContactModelNames S::*names) {
    auto& n = b.within(names);
    n.key("normal", &ContactModelNames::normal, "normal contact family (dpm/contact/): linear spring-dashpot or Hertz-Mindlin")
        .choices(normal_families().names());
    n.key("tangential", &ContactModelNames::tangential, "tangential contact family: Coulomb-limited spring, or none (smooth)")
        .choices(tangential_families().names());
    n.key("rolling", &ContactModelNames::rolling, "rolling resistance family: none, or constant torque mu_r R* |F_n|")
        .choices(rolling_families().names());
    n.key("cohesion", &ContactModelNames::cohesion, "cohesion family").choices(cohesion_families().names());
    b.key("rolling_friction", &S::rolling_friction, "rolling friction coefficient mu_r (rolling = \"constant\"; pairs and walls)")
        .min(0.0)
        .max(1.0);
    b.key("youngs_modulus", &S::youngs_modulus, "Young's modulus of the particles and walls (normal = \"hertz\")")
        .units("Pa")
        .min(1e4)
        .max(1e12);
    b.key("poisson_ratio", &S::poisson_ratio, "Poisson ratio (normal = \"hertz\")").min(0.0, false).max(0.5, false);
    b.key("impact_speed", &S::impact_speed,
          "characteristic impact speed at which the Hertz collision time sets the time step (normal = \"hertz\")")
        .units("m/s")
        .min(0.0, false)
        .max(100.0);
}

}  // namespace mlf::dpm
