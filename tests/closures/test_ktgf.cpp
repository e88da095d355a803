// KTGF closures against values computed by hand from the docs/physics/tfm.md §5 formulas.
// Common state unless stated: ε_s = 0.3, Θ = 0.01 m²/s², ρ_s = 2500 kg/m³, d = 500 µm, e = 0.9.
#include <cmath>

#include <gtest/gtest.h>

#include "closures/ktgf/ktgf_set.hpp"
#include "core/errors.hpp"

namespace mlf::ktgf {
namespace {

constexpr double kEps = 0.3, kTheta = 0.01, kRho = 2500.0, kD = 5e-4, kE = 0.9;
// g₀_CS(0.3) = (1 − 0.15)/0.7³ = 0.85/0.343 = 2.478134 (docs/physics/tfm.md §5: 2.478).
constexpr double kG0 = 0.85 / 0.343;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(KtgfRdf, CarnahanStarlingAtPointThree) {
    CarnahanStarling cs;
    EXPECT_NEAR(cs.g0(0.3), 2.478, 5e-4);
    // g₀′ = (2.5 − 0.3)/0.7⁴ = 2.2/0.2401 = 9.16285
    EXPECT_NEAR(cs.dg0(0.3), 2.2 / 0.2401, 1e-10);
}

TEST(KtgfRdf, MaAhmadiWithPaperCoefficient) {
    // numerator 1 + 0.75 + 4.5904·0.09 + 4.515439·0.027 = 2.285053;
    // (0.3/0.64356)³ = 0.101297, (1 − 0.101297)^0.678021 = 0.930145 → g₀ = 2.45666
    MaAhmadi ma;
    EXPECT_NEAR(ma.g0(0.3), 2.45666, 2e-5);
    // The paper's 4.5904 (not MFiX's 4.5094): at ε = 0.3 the two differ by 0.0081·0.09/0.930 = 7.8e-4.
    EXPECT_GT(ma.g0(0.3) - 2.285053 / 0.930145 + 0.0081 * 0.09 / 0.930145, 0.0);
}

TEST(KtgfRdf, LunSavage) {
    // (1 − 0.3/0.64)^(−2.5·0.64) = 0.53125^(−1.6) = exp(1.6·0.632523) = 2.75120
    LunSavage ls;
    EXPECT_NEAR(ls.g0(0.3), 2.75120, 1e-5);
}

TEST(KtgfRdf, DerivativesMatchFiniteDifferences) {
    const double h = 1e-6;
    const RdfVariant models[] = {CarnahanStarling{}, MaAhmadi{}, LunSavage{}};
    for (const auto& m : models)
        std::visit(
            [&](const auto& g) {
                for (double eps : {0.05, 0.3, 0.55}) {
                    const double fd = (g.g0(eps + h) - g.g0(eps - h)) / (2 * h);
                    EXPECT_LT(rel(g.dg0(eps), fd), 1e-6) << g.info.name << " at " << eps;
                }
            },
            m);
}

TEST(KtgfPressure, LunPressureAndDerivative) {
    // p_s = 0.3·2500·0.01·(1 + 2·1.9·0.3·2.478134) = 7.5·3.825073 = 28.68805 Pa
    SolidsPressureLun p;
    EXPECT_NEAR(p.p_s(kEps, kG0, kTheta, kRho, kE), 28.68805, 1e-4);
    CarnahanStarling cs;
    const double h = 1e-6;
    const double fd = (p.p_s(kEps + h, cs.g0(kEps + h), kTheta, kRho, kE) -
                       p.p_s(kEps - h, cs.g0(kEps - h), kTheta, kRho, kE)) / (2 * h);
    EXPECT_LT(rel(p.dp_s_deps(kEps, kG0, cs.dg0(kEps), kTheta, kRho, kE), fd), 1e-6);
}

TEST(KtgfViscosity, LunBulkViscosity) {
    // λ = (4/3)·0.09·2500·5e-4·2.478134·1.9·√(0.01/π) = 0.2·2.478134·1.9·0.0564190 = 0.0531292·... = 0.0398469 Pa s
    BulkViscosityLun b;
    EXPECT_NEAR(b.lambda_s(kEps, kG0, kTheta, kRho, kD, kE), 0.0398469, 1e-6);
}

TEST(KtgfViscosity, GidaspowShearViscosity) {
    // μ_dil = (5/96)·2500·5e-4·√(0.01π) = 0.0651042·0.177245 = 0.0115394
    // dilute part 2·0.0115394/(1.9·2.478134)·(1 + 0.8·1.9·2.478134·0.3)² = 0.00490113·2.130037² = 0.0222385
    // collisional part 0.8·0.09·2500·5e-4·2.478134·1.9·0.0564190 = 0.0239082 → μ_s = 0.0461467 Pa s
    ShearViscosityGidaspow g;
    EXPECT_NEAR(g.mu_s(kEps, kG0, kTheta, kRho, kD, kE), 0.0461467, 1e-6);
}

TEST(KtgfViscosity, KuipersVariantScalesOnlyTheDilutePart) {
    // μ_K − μ_G = 0.016 × dilute part 0.0222385 = 3.55817e-4
    ShearViscosityGidaspow g;
    ShearViscosityKuipers k;
    EXPECT_NEAR(k.mu_s(kEps, kG0, kTheta, kRho, kD, kE) - g.mu_s(kEps, kG0, kTheta, kRho, kD, kE), 0.016 * 0.0222385,
                1e-8);
}

TEST(KtgfConductivity, GidaspowAndKuipers) {
    // κ_dil = (75/384)·2500·5e-4·0.177245 = 0.0432740; dilute part 2·0.0432740/(1.9·2.478134)·
    // (1 + 1.2·1.9·2.478134·0.3)² = 0.0183799·2.695056² = 0.133505; collisional
    // 2·0.09·2500·5e-4·2.478134·1.9·0.0564190 = 0.0597704 → κ_s = 0.193276
    ConductivityGidaspow g;
    ConductivityKuipers k;
    EXPECT_NEAR(g.kappa_s(kEps, kG0, kTheta, kRho, kD, kE), 0.193276, 2e-6);
    EXPECT_NEAR(k.kappa_s(kEps, kG0, kTheta, kRho, kD, kE) - g.kappa_s(kEps, kG0, kTheta, kRho, kD, kE),
                0.02513 * 0.133505, 1e-7);
}

TEST(KtgfDissipation, HaffCoolingTimeFromLun) {
    // γ = 12·0.19·0.09·2500·2.478134·0.01^1.5/(5e-4·√π) = 1271.28·... = 1434.49 W/m³;
    // (3/2)ε_sρ_s dΘ/dt = −γ and Θ = Θ₀/(1+t/t₀)² give t₀ = 2Θ₀·(3/2)ε_sρ_s/γ = 3·0.3·2500·0.01/1434.49
    // = 15.685 ms (docs/physics/tfm.md §5: 15.7 ms).
    DissipationLun lun;
    const double gamma = lun.gamma_s(kEps, kG0, kTheta, 0.0, kRho, kD, kE);
    EXPECT_NEAR(gamma, 1434.49, 0.01);
    const double t0 = 3.0 * kEps * kRho * kTheta / gamma;
    EXPECT_NEAR(t0, 0.0157, 5e-5);
    // 1/t₀ = 4(1−e²)ε_s g₀ √Θ₀/(d√π) = 4·0.19·0.3·2.478134·0.1/8.86227e-4 = 63.755 1/s
    EXPECT_NEAR(1.0 / t0, 4 * 0.19 * 0.3 * kG0 * 0.1 / (kD * std::sqrt(M_PI)), 1e-9);
}

TEST(KtgfDissipation, JenkinsSavageEqualsLunWithoutCompressionAndAddsIt) {
    DissipationLun lun;
    DissipationJenkinsSavage js;
    EXPECT_NEAR(js.gamma_s(kEps, kG0, kTheta, 0.0, kRho, kD, kE), lun.gamma_s(kEps, kG0, kTheta, 0.0, kRho, kD, kE),
                1e-9);
    // ∇·u = 10 1/s: γ_JS = 3·0.19·0.09·2500·2.478134·0.01·(4/5e-4·0.0564190 − 10)
    // = 3.178206·(451.352 − 10) = 1402.71
    EXPECT_NEAR(js.gamma_s(kEps, kG0, kTheta, 10.0, kRho, kD, kE), 1402.71, 0.01);
}

TEST(KtgfGasParticle, DampingAndKochSangani) {
    GasDamping damp;
    EXPECT_DOUBLE_EQ(damp.coefficient(1000.0), 3000.0);
    // 81·0.3·(1.8e-5)²·0.25/(2.478134·1.25e-10·2500·√(0.01π)) = 1.96830e-9/1.37259e-7 = 0.0143397 W/m³
    SlipProductionKochSangani ks;
    EXPECT_NEAR(ks.production(kEps, kG0, kTheta, 0.25, 1.8e-5, kRho, kD), 0.0143397, 1e-7);
}

TEST(KtgfAlgebraicTheta, SimpleShearGivesBagnoldScaling) {
    // trD = 0, tr(D²) = γ̇²/2 → Θ = K₃γ̇²/(K₄ε_s) (docs/physics/tfm.md §5). γ̇ = 10 1/s:
    // OpenFOAM form (f = 1): K₃ = ½·5e-4·2500·[(√π/6.3)(1 + 0.4·1.9·1.7·0.743440) + 1.6·0.743440·1.9/√π]
    //   = 0.625·[0.281341·1.960523 + 1.275117] = 1.141667; K₄ = 12·0.19·2500·2.478134/8.86227e-4
    //   = 1.59384e7 → Θ = 1.141667·100/(1.59384e7·0.3) = 2.38763e-5
    AlgebraicTheta of;
    const double gd = 10.0;
    EXPECT_NEAR(of.theta(kEps, kG0, 0.0, 0.5 * gd * gd, kRho, kD, kE), 2.38763e-5, 2e-9);
    // MFiX form, f = (3e+1)/2 = 1.85: K₃ = 0.625·[0.281341·2.810523 + 1.275117] = 1.291122 → 2.70020e-5
    AlgebraicTheta mf{true};
    EXPECT_NEAR(mf.theta(kEps, kG0, 0.0, 0.5 * gd * gd, kRho, kD, kE), 2.70020e-5, 2e-9);
}

TEST(KtgfAlgebraicTheta, BalancesProductionAndDissipation) {
    // Compression trD = −1, tr(D²) = 1: the root must satisfy (−p_s trD + 2μ_s tr(D²) + (λ−⅔μ... ) = γ,
    // written in K form: −(K₁ε+ρ)εΘ trD + K₂ε√Θ tr²D + 2K₃ε√Θ tr(D²) = K₄ε²Θ^(3/2).
    AlgebraicTheta of;
    const double th = of.theta(kEps, kG0, -1.0, 1.0, kRho, kD, kE);
    const double sp = std::sqrt(M_PI);
    const double K1 = 2 * 1.9 * kRho * kG0, K4 = 12 * 0.19 * kRho * kG0 / (kD * sp);
    const double K3 = 0.5 * kD * kRho * ((sp / (3 * 2.1)) * (1 + 0.4 * 1.9 * 1.7 * kEps * kG0) + 1.6 * kEps * kG0 * 1.9 / sp);
    const double K2 = 4 * kD * kRho * 1.9 * kEps * kG0 / (3 * sp) - 2.0 / 3.0 * K3;
    const double production = (K1 * kEps + kRho) * kEps * th + K2 * kEps * std::sqrt(th) + 2 * K3 * kEps * std::sqrt(th);
    EXPECT_LT(rel(production, K4 * kEps * kEps * std::pow(th, 1.5)), 1e-10);
    EXPECT_NEAR(th, 5.12240e-6, 1e-10);
}

TEST(KtgfFriction, SchaefferMfixPstarAndCap) {
    FrictionSchaeffer f;
    // ε_s = 0.61 → ε_g* − ε_g = 0.4 − 0.39 = 0.01: P* = 1e24·1e-20 = 1e4 Pa, dP*/dε = 10·1e24·1e-18 = 1e7 Pa
    EXPECT_NEAR(f.p_f(0.61), 1e4, 1e-4 * 1e4);
    EXPECT_NEAR(f.dp_f_deps(0.61), 1e7, 1e-4 * 1e7);
    EXPECT_EQ(f.p_f(0.59), 0.0);
    // simple shear D_xz = 0.5 → I₂D = 0.25; μ_f = 1e4·sin 28.5°/(2·0.5) = 4771.6 → capped at 100 Pa s
    const double i2d = second_invariant_deviatoric_2d(0.0, 0.0, 0.5);
    EXPECT_DOUBLE_EQ(i2d, 0.25);
    EXPECT_DOUBLE_EQ(f.mu_f(0.61, i2d), 100.0);
    // ε_s = 0.602: P* = 1e24·0.002^10 = 1.024e-3 Pa, μ_f = 1.024e-3·0.477159 = 4.886e-4 Pa s (below the cap)
    EXPECT_NEAR(f.mu_f(0.602, i2d), 1.024e-3 * std::sin(28.5 * M_PI / 180.0), 1e-9);
    // Uniaxial compression D_xx = −1: I₂D = (1 + 0 + 1)/6 = 1/3
    EXPECT_NEAR(second_invariant_deviatoric_2d(-1.0, 0.0, 0.0), 1.0 / 3.0, 1e-15);
}

TEST(KtgfFriction, JohnsonJacksonOpenFoamTutorialValues) {
    FrictionJohnsonJackson f;
    // ε_s = 0.55: 0.05·0.05²/0.07⁵ = 1.25e-4/1.6807e-6 = 74.3738 Pa
    EXPECT_NEAR(f.p_f(0.55), 74.3738, 1e-3);
    EXPECT_EQ(f.p_f(0.45), 0.0);
    const double h = 1e-7;
    EXPECT_LT(rel(f.dp_f_deps(0.55), (f.p_f(0.55 + h) - f.p_f(0.55 - h)) / (2 * h)), 1e-6);
    EXPECT_NEAR(f.mu_f(0.55, 1.0), 0.5 * 74.3738 * std::sin(28.5 * M_PI / 180.0), 1e-3);
}

TEST(KtgfWall, JohnsonJacksonZeroSpecularityIsFreeSlip) {
    JohnsonJacksonWall w{0.0, 0.9, 0.63};
    EXPECT_EQ(w.slip_coefficient(kEps, kG0, kTheta, 0.05, kRho), 0.0);
    // φ′ = 0.5: c = π·0.3·2.478134·0.5·√0.03/(6·(0.05/2500)·0.63) = 0.202268/7.56e-5 = 2675.5 1/m
    JohnsonJacksonWall w2{0.5, 0.9, 0.63};
    EXPECT_NEAR(w2.slip_coefficient(kEps, kG0, kTheta, 0.05, kRho), 2675.5, 0.5);
}

TEST(KtgfSet, ResolvesNamesAndRejectsUnknownOnes) {
    const auto& r = ktgf_registries();
    EXPECT_EQ(r.rdf.names().size(), 3u);
    KtgfSet set = make_ktgf_set(KtgfModelNames{"ma_ahmadi", "kuipers", "kuipers", "jenkins_savage", "johnson_jackson"},
                                KtgfCoefficients{});
    EXPECT_TRUE(std::holds_alternative<MaAhmadi>(set.rdf));
    EXPECT_TRUE(std::holds_alternative<ShearViscosityKuipers>(set.viscosity));
    EXPECT_TRUE(std::holds_alternative<FrictionJohnsonJackson>(set.friction));
    KtgfModelNames bad;
    bad.rdf = "carnahan_starlin";
    try {
        make_ktgf_set(bad, KtgfCoefficients{});
        FAIL() << "expected InputError";
    } catch (const InputError& err) {
        EXPECT_NE(std::string(err.what()).find("carnahan_starling"), std::string::npos) << err.what();
    }
    KtgfCoefficients c;
    c.e = 1.2;
    EXPECT_THROW(make_ktgf_set(KtgfModelNames{}, c), InputError);
    c.e = 0.9;
    c.c_mu = -1.0;
    EXPECT_THROW(make_ktgf_set(KtgfModelNames{}, c), InputError);
}

}  // namespace
}  // namespace mlf::ktgf
