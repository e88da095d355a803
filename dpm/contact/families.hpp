#pragma once
// The registries of contact-family names (core/registry.hpp): name → kind, with the description
// and reference a user chooses by (`mlf` lists them in case-file errors as did-you-mean).
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "dpm/contact/model.hpp"

namespace mlf {
class TableSpec;
class CaseTable;
}  // namespace mlf

namespace mlf::dpm {

const Registry<NormalKind>& normal_families();
const Registry<TangentialKind>& tangential_families();
const Registry<RollingKind>& rolling_families();
const Registry<CohesionKind>& cohesion_families();

// Looks every name up (InputError with did-you-mean for an unknown one).
ContactFamilies resolve_contact_families(const ContactModelNames& names, bool clip);
std::string to_string(NormalKind k);

// The case keys of the model choice, shared by [dpm.contact] and [ktgf]: normal, tangential,
// rolling, cohesion (choices from the registries: file:line and did-you-mean on a misspelling),
// youngs_modulus, poisson_ratio, impact_speed (normal "hertz"), rolling_friction (rolling "constant").
void add_contact_family_keys(TableSpec& t);
ContactModelNames contact_model_names(const CaseTable& t);

}  // namespace mlf::dpm
