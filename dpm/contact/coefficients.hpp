#pragma once
// Coefficients of one contact pair (species–species or species–wall) as the contact families of
// dpm/contact/ read them in the pair loop; filled once by dpm/contact_model.cpp from the material
// parameters. Every family reads only its own fields; the rest stay zero.
namespace mlf::dpm {

struct ContactCoefficients {
    // normal "linear" (dpm/contact/normal_linear.hpp) and the tangential spring of that model
    double k_n = 0, eta_n = 0, k_t = 0, eta_t = 0;
    // tangential "coulomb" (dpm/contact/tangential_coulomb.hpp)
    double mu = 0;
    // normal "hertz" (dpm/contact/normal_hertz.hpp): F = hertz_k δ^{3/2} + hertz_damping δ^{1/4} v_n,
    // Mindlin's tangential stiffness k_t = mindlin_k δ^{1/2}, η_t = eta_t_ratio η_n(δ)
    double hertz_k = 0, hertz_damping = 0, mindlin_k = 0, eta_t_ratio = 0;
    // rolling "constant" (dpm/contact/rolling_constant.hpp): |M_r| = mu_r R* |F_n|
    double mu_r = 0, r_eff = 0;
    // cohesion "van_der_waals" (dpm/contact/cohesion_van_der_waals.hpp): f_c = vdw_ar6 / s²,
    // vdw_ar6 = A R* / 6, s capped below at vdw_s_min, no force from vdw_s_cut on
    double vdw_ar6 = 0, vdw_s_min = 0, vdw_s_cut = 0;
    double m_eff = 0;
    double t_c = 0;  // collision duration (Hertz: at the characteristic impact speed)
};

// What a normal family returns for one contact; the tangential and rolling families read it.
struct NormalForce {
    double fn = 0;       // repulsive magnitude, N (the force on a is −fn n, n from a to b)
    double elastic = 0;  // its elastic part, N (fn − elastic is the dashpot's)
    double k_t = 0;      // tangential spring stiffness at this overlap, N/m
    double eta_t = 0;    // tangential damping at this overlap, N s/m
};

}  // namespace mlf::dpm
