#include "dpm/contact/families.hpp"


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
