#pragma once
// Plane walls on the axes whose boundary is `walls` (dpm/domain/domain.hpp): wall 2a at lo[a]
// (outward normal −e_a) and wall 2a+1 at hi[a]. A particle of radius r touches a wall when its gap
// (distance of the centre to the plane) is below r; the overlap δ = r − gap enters the same
// contact model as a pair, with the species–wall coefficients (m* = m, R* = r) and the wall at
// rest. Each particle carries a tangential-spring history for each of its six possible walls
// (18 doubles), permuted with it when the neighbour list reorders the particles.
#include <array>
#include <vector>

#include "dpm/domain/domain.hpp"

namespace mlf::dpm {

// The walls of a domain as indices 0..5 (2a: lower, 2a+1: upper wall of axis a).
inline std::vector<int> active_walls(const Domain& d) {
    std::vector<int> w;
    for (int a = 0; a < 3; ++a)
        if (d.walls(a)) w.push_back(2 * a), w.push_back(2 * a + 1);
    return w;
}

}  // namespace mlf::dpm
