// Richardson extrapolation of the levels stage (workflows/levels.hpp) on exact sequences.
#include <gtest/gtest.h>

#include <cmath>

#include "workflows/levels.hpp"

// f(h) = f0 + C h^p on h, h/2, h/4: the order and the limit come back exactly.
TEST(Levels, RichardsonRecoversOrderAndLimit) {
    for (double p : {1.0, 2.0, 1.5}) {
        auto f = [&](double h) { return 3.0 - 0.7 * std::pow(h, p); };
        const auto r = mlf::richardson(f(0.4), f(0.2), f(0.1), 2.0);
        EXPECT_TRUE(r.converged);
        EXPECT_EQ(r.status, "monotone");
        EXPECT_NEAR(r.order, p, 1e-12);
        EXPECT_NEAR(r.extrapolated, 3.0, 1e-12);
    }
}

TEST(Levels, RichardsonSaysWhereItDoesNotConverge) {
    EXPECT_EQ(mlf::richardson(1.0, 2.0, 1.5, 2.0).status, "oscillatory");
    EXPECT_FALSE(mlf::richardson(1.0, 2.0, 1.5, 2.0).converged);
    EXPECT_EQ(mlf::richardson(1.0, 2.0, 4.0, 2.0).status, "divergent");
    EXPECT_TRUE(mlf::richardson(2.0, 2.0, 2.0, 2.0).converged);
    EXPECT_EQ(mlf::richardson(2.0, 2.0, 2.0, 2.0).status, "grid-independent");
}
