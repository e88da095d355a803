#pragma once
// Synthetic drag tables for the fitting tests: a law sampled on a (phi, Re) grid, optionally with
// multiplicative Gaussian noise F (1 + rel_noise z) from a seeded generator.
#include <random>
#include <vector>

#include "fitting/drag_table.hpp"

namespace mlf::fitting::test {

template <class Law>
DragData synthetic(const Law& law, const std::vector<double>& phis, const std::vector<double>& res, double rel_noise,
                   std::mt19937_64* rng, bool with_sigma = false) {
    DragData d;
    d.source = "synthetic";
    std::normal_distribution<double> z(0.0, 1.0);
    for (double phi : phis)
        for (double re : res) {
            const double F = law(phi, re);
            d.phi.push_back(phi);
            d.re.push_back(re);
            d.F.push_back(rng ? F * (1.0 + rel_noise * z(*rng)) : F);
            if (with_sigma) d.sigma.push_back(rel_noise * F);
        }
    return d;
}

}  // namespace mlf::fitting::test
