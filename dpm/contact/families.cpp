#include "dpm/contact/families.hpp"

#include "core/case_file.hpp"

namespace mlf::dpm {

const Registry<NormalKind>& normal_families() {
    static const Registry<NormalKind> r = [] {
        Registry<NormalKind> g("normal contact family");
        g.add({"linear", "linear spring-dashpot, eta_n from e_n", "F_n = k_n delta + eta_n v_n",
               "small overlaps; e independent of the impact speed", "Cundall & Strack 1979, Geotechnique 29:47"},
              [] { return NormalKind::Linear; });
        g.add({"hertz", "Hertz-Mindlin with a restitution-based dashpot",
               "F_n = k_H delta^1.5 + alpha(e) sqrt(m* k_H) delta^0.25 v_n, k_t = 8 G* sqrt(R* delta)",
               "elastic small-strain contacts below the yield speed",
               "Tsuji, Tanaka & Ishida 1992, Powder Technol. 71:239"},
              [] { return NormalKind::Hertz; });
        return g;
    }();
    return r;
}

const Registry<TangentialKind>& tangential_families() {
    static const Registry<TangentialKind> r = [] {
        Registry<TangentialKind> g("tangential contact family");
        g.add({"coulomb", "Coulomb-limited tangential spring with history and dashpot",
               "|F_t| <= mu |F_n|", "constant friction coefficient", "Cundall & Strack 1979, Geotechnique 29:47"},
              [] { return TangentialKind::Coulomb; });
        g.add({"none", "smooth spheres, no tangential force", "", "frictionless grains", ""},
              [] { return TangentialKind::None; });
        return g;
    }();
    return r;
}

const Registry<RollingKind>& rolling_families() {
    static const Registry<RollingKind> r = [] {
        Registry<RollingKind> g("rolling contact family");
        g.add({"none", "no rolling resistance", "", "", ""}, [] { return RollingKind::None; });
        g.add({"constant", "constant directional rolling torque mu_r R* |F_n|", "M_r = -mu_r R* |F_n| w_rel/|w_rel|",
               "resistance independent of the rolling speed",
               "Ai, Chen, Rotter & Ooi 2011, Powder Technol. 206:269 (model A)"},
              [] { return RollingKind::Constant; });
        return g;
    }();
    return r;
}

const Registry<CohesionKind>& cohesion_families() {
    static const Registry<CohesionKind> r = [] {
        Registry<CohesionKind> g("cohesion contact family");
        g.add({"none", "no cohesion", "", "", ""}, [] { return CohesionKind::None; });
        g.add({"van_der_waals", "Hamaker van der Waals attraction, Derjaguin limit, capped and cut off",
               "f_c = A R* / (6 s^2), s_min <= s < s_cut (R* = r for a wall)",
               "smooth spheres, gaps s << R*, no retardation", "Hamaker 1937, Physica 4:1058; Ye, van der Hoef & "
               "Kuipers 2004, Powder Technol. 139:129"},
              [] { return CohesionKind::VanDerWaals; });
        return g;
    }();
    return r;
}

ContactFamilies resolve_contact_families(const ContactModelNames& n, bool clip) {
    ContactFamilies f;
    f.normal = normal_families().create(n.normal);
    f.tangential = tangential_families().create(n.tangential);
    f.rolling = rolling_families().create(n.rolling);
    f.cohesion = cohesion_families().create(n.cohesion);
    f.clip = clip;
    return f;
}

std::string to_string(NormalKind k) { return k == NormalKind::Linear ? "linear" : "hertz"; }

void add_contact_family_keys(TableSpec& t) {
    t.key("normal", ValueType::String, "normal contact family (dpm/contact/): linear spring-dashpot or Hertz-Mindlin")
        .default_value(std::string("linear"))
        .choices(normal_families().names());
    t.key("tangential", ValueType::String, "tangential contact family: Coulomb-limited spring, or none (smooth)")
        .default_value(std::string("coulomb"))
        .choices(tangential_families().names());
    t.key("rolling", ValueType::String, "rolling resistance family: none, or constant torque mu_r R* |F_n|")
        .default_value(std::string("none"))
        .choices(rolling_families().names());
    t.key("cohesion", ValueType::String, "cohesion family").default_value(std::string("none")).choices(cohesion_families().names());
    t.key("rolling_friction", ValueType::Real, "rolling friction coefficient mu_r (rolling = \"constant\"; pairs and walls)")
        .default_value(0.0)
        .min(0.0)
        .max(1.0);
    t.key("youngs_modulus", ValueType::Real, "Young's modulus of the particles and walls (normal = \"hertz\")")
        .units("Pa")
        .default_value(6.3e10)
        .min(1e4)
        .max(1e12);
    t.key("poisson_ratio", ValueType::Real, "Poisson ratio (normal = \"hertz\")").default_value(0.25).min(0.0, false).max(0.5, false);
    t.key("impact_speed", ValueType::Real,
          "characteristic impact speed at which the Hertz collision time sets the time step (normal = \"hertz\")")
        .units("m/s")
        .default_value(1.0)
        .min(0.0, false)
        .max(100.0);
}

ContactModelNames contact_model_names(const CaseTable& t) {
    return {t.string("normal"), t.string("tangential"), t.string("rolling"), t.string("cohesion")};
}

namespace {
template <class N, class C>
ContactModelVariant pick(const ContactFamilies& f) {
    const bool coulomb = f.tangential == TangentialKind::Coulomb;
    const bool rolling = f.rolling == RollingKind::Constant;
    if (coulomb)
        return rolling ? ContactModelVariant{ContactModel<N, TangentialCoulomb, RollingConstant, C>{}}
                       : ContactModelVariant{ContactModel<N, TangentialCoulomb, RollingNone, C>{}};
    return rolling ? ContactModelVariant{ContactModel<N, TangentialNone, RollingConstant, C>{}}
                   : ContactModelVariant{ContactModel<N, TangentialNone, RollingNone, C>{}};
}
template <class N>
ContactModelVariant pick(const ContactFamilies& f) {
    return f.cohesion == CohesionKind::VanDerWaals ? pick<N, CohesionVanDerWaals>(f) : pick<N, CohesionNone>(f);
}
}  // namespace

ContactModelVariant make_contact_model(const ContactFamilies& f) {
    if (f.clip) return f.normal == NormalKind::Linear ? pick<NormalLinear<true>>(f) : pick<NormalHertz<true>>(f);
    return f.normal == NormalKind::Linear ? pick<NormalLinear<false>>(f) : pick<NormalHertz<false>>(f);
}

}  // namespace mlf::dpm
