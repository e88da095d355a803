#pragma once
// Bubble detection in a two-fluid solution (docs/physics/tfm.md §5): cells with ε_g > 0.8 form bubbles;
// the connected region (4-neighbour) that touches the top row is the freeboard, every other
// region is a bubble, of equivalent diameter d_b = √(4A/π) in the x–z plane.
#include <vector>

#include "tfm/tfm_state.hpp"

namespace mlf::tfm {

struct Bubble {
    double area = 0.0;          // m²
    double diameter = 0.0;      // √(4A/π) [m]
    double x = 0.0, z = 0.0;    // centroid [m]
    double z_top = 0.0;         // highest cell centre (nose) [m]
    double width = 0.0, height = 0.0;  // extents [m]
    int cells = 0;
};

// Bubbles, largest first.
std::vector<Bubble> find_bubbles(const grid::StaggeredGrid& g, const grid::CellField& eps_s, double eps_g_threshold = 0.8);

}  // namespace mlf::tfm
