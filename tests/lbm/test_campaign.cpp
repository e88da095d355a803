// The campaign's point list and its Richardson extrapolation, on constructed input with a known answer.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "lbm/campaign.hpp"

using namespace mlf::lbm;

TEST(Campaign, RichardsonRecoversASecondOrderLimit) {
    // F(d) = 7 + 30/d^2 exactly: the pair (8, 12) gives the limit 7, and the fine value's distance
    // from it, 30/144.
    const auto F = [](double d) { return 7.0 + 30.0 / (d * d); };
    const Richardson r = richardson(F(8), F(12), 8, 12);
    EXPECT_NEAR(r.value, 7.0, 1e-12);
    EXPECT_NEAR(r.disc, 30.0 / 144.0, 1e-12);
    EXPECT_NEAR(r.correction, -30.0 / 64.0, 1e-12);
    // A first-order error with order 1.
    const Richardson r1 = richardson(2.0 + 1.0 / 10, 2.0 + 1.0 / 15, 10, 15, 1.0);
    EXPECT_NEAR(r1.value, 2.0, 1e-12);
    EXPECT_NEAR(r1.disc, 1.0 / 15, 1e-12);
    // Equal values: no correction, no discretisation error.
    EXPECT_DOUBLE_EQ(richardson(5.0, 5.0, 8, 12).disc, 0.0);
}

TEST(Campaign, PointsClippedPerPhiWithAPairPerPhi) {
    CampaignSettings s;
    s.arrays = {"random"};
    s.phi = {0.3, 0.6};
    s.re = {0.0, 5.0, 20.0};
    s.re_limit = {30.0, 10.0};
    s.d = {8.0};
    s.resolution_ratio = 1.5;
    const auto p = campaign_points(s);
    // φ = 0.3: Re 0, 5, 20 and its limit 30; φ = 0.6: Re 0, 5 and its limit 10.
    ASSERT_EQ(p.size(), 7u);
    EXPECT_EQ(p[3].re, 30.0);
    EXPECT_EQ(p[6].re, 10.0);
    EXPECT_EQ(p[5].re, 5.0);
    // One pair per φ: the coarse d is stable at that φ's largest Re (stable_resolution), the fine
    // one 1.5 times it.
    DragPointSpec q;
    q.kind = ArrayKind::Random;
    q.phi = 0.3;
    q.re = 30.0;
    const double d03 = std::max(8.0, std::ceil(stable_resolution(q)));
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(p[k].d, d03);
        EXPECT_EQ(p[k].d_fine, std::round(1.5 * d03));
    }
    q.phi = 0.6;
    q.re = 10.0;
    EXPECT_EQ(p[6].d, std::max(8.0, std::ceil(stable_resolution(q))));
    // Without re_limit: the full product.
    s.re_limit.clear();
    s.resolution_ratio = 0;
    EXPECT_EQ(campaign_points(s).size(), 6u);
}
