// Contact coefficients against the numbers of docs/physics/dpm.md §4 (computed from the formulas).
#include <cmath>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dem_fixture.hpp"

using namespace mlf;
using namespace mlf::dpm;

namespace {
double glass_mass(double d) { return 2526.0 * M_PI * d * d * d / 6.0; }
}  // namespace

TEST(ContactModel, CollisionTimesOfReferenceTable) {
    // Pair of 2.5 mm glass spheres (m_eff = m/2): t_c = 1.21e-4 s at k = 7e3, e = 0.97;
    // 3.2e-5 s at k = 1e5, e = 0.9. 1.5 mm glass at 7e3, 0.97: 5.6e-5 s.
    const double m25 = 0.5 * glass_mass(2.5e-3), m15 = 0.5 * glass_mass(1.5e-3);
    auto tc = [](double k, double m, double e) {
        return collision_time(k, m, damping_from_restitution(k, m, e, ContactEnd::Overlap), ContactEnd::Overlap);
    };
    EXPECT_NEAR(tc(7e3, m25, 0.97), 1.21e-4, 0.005e-4);
    EXPECT_NEAR(tc(1e5, m25, 0.90), 3.2e-5, 0.05e-5);
    EXPECT_NEAR(tc(7e3, m15, 0.97), 5.6e-5, 0.05e-5);
}

TEST(ContactModel, DampingInvertsRestitutionForBothContactEnds) {
    const double k = 1e4, m = glass_mass(2.5e-3);
    for (double e : {0.3, 0.5, 0.7, 0.9, 0.97, 1.0})
        for (ContactEnd end : {ContactEnd::Overlap, ContactEnd::Force}) {
            const double eta = damping_from_restitution(k, m, e, end);
            EXPECT_NEAR(restitution_from_damping(k, m, eta, end), e, 1e-12);
        }
}

TEST(ContactModel, SchwagerPoschelShiftOfNominalRestitution) {
    // η from the overlap formula at e = 0.900, read with the force-based contact end: 0.902
    // (docs/physics/dpm.md §4, 2.5 mm glass at k = 1e5 N/m).
    const double k = 1e5, m = 0.5 * glass_mass(2.5e-3);
    const double eta = damping_from_restitution(k, m, 0.9, ContactEnd::Overlap);
    EXPECT_NEAR(restitution_from_damping(k, m, eta, ContactEnd::Force), 0.902, 0.0005);
    EXPECT_THROW(damping_from_restitution(k, m, 0.2, ContactEnd::Force), InputError);
    EXPECT_THROW(damping_from_restitution(k, m, 1.2, ContactEnd::Overlap), InputError);
}

TEST(ContactModel, MissingMaterialPairIsInputError) {
    std::vector<Species> sp{test::glass()};
    MaterialPairParams p{1e4, 0.9, 2.0 / 7.0, 0.5, 0.1};
    EXPECT_THROW(ContactTable(sp, {"glass"}, {{{"glass", "glass"}, p}}, ContactEnd::Overlap), InputError);
}
