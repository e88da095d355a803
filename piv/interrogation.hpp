#pragma once
// Interrogation areas: the image divided into n × n pixel areas that overlap by a fraction
// (their corners `step` = round(n (1 − overlap)) pixels apart), the PIV velocity of each area from
// the correlation peak of an image pair (eq. 8 of Deen et al. 2006, Chem. Eng. Sci. 62, 28-44:
// v = s_p/(M Δt) with M = 1/pixel), and the DPM's own answer on the same areas: the mean velocity
// of the front-layer particles whose centres lie in the area (each particle's velocity averaged
// over the two frames), which PIV is meant to measure.
// Each area of the first image is searched for in a window twice its size in the second
// (piv/correlation.hpp), so displacements up to half the area are measured without loss of pairs.
#include <vector>

#include "piv/correlation.hpp"
#include "piv/render.hpp"

namespace mlf::piv {

struct AreaGrid {
    int n = 32, step = 16;  // area size and spacing [px]
    int nx = 0, nz = 0;     // areas along x and z
    double pixel = 0.0, x0 = 0.0, z0 = 0.0;
    int count() const { return nx * nz; }
    int corner_i(int a) const { return (a % nx) * step; }
    int corner_j(int a) const { return (a / nx) * step; }
    double centre_x(int a) const { return x0 + (corner_i(a) + 0.5 * n) * pixel; }
    double centre_z(int a) const { return z0 + (corner_j(a) + 0.5 * n) * pixel; }
};

// The areas of `image`; InputError if an area of n pixels does not fit in the image, or the
// overlap is not in [0, 1).
AreaGrid make_area_grid(const Image& image, int n, double overlap);

// The n × n pixels of `image` with lower-left corner (i0, j0); pixels outside the image are 0.
std::vector<double> extract(const Image& image, int i0, int j0, int n);


struct PivVector {
    double dx = 0.0, dz = 0.0;  // displacement [px]
    double u = 0.0, w = 0.0;    // velocity [m/s] along x and z
    double peak = 0.0;
    bool valid = false;
};

// Correlates every area of `a` with `b`, taken `dt` seconds later.
std::vector<PivVector> piv_field(const Image& a, const Image& b, double dt, const AreaGrid& grid, Correlator& c);

// The normalised median test of Westerweel & Scarano (2005, Exp. Fluids 39, 1096): a vector whose
// distance from the median of its (up to 8) valid neighbours, per component, exceeds `threshold`
// times the neighbours' median distance from that median plus `eps` px is marked invalid.
// Returns the number of vectors rejected.
int median_test(std::vector<PivVector>& field, const AreaGrid& grid, double threshold = 2.0, double eps = 0.1);

struct AreaReference {
    double u = 0.0, w = 0.0;  // mean front-layer particle velocity [m/s]
    int count = 0;            // front-layer particles in the area
    double eps_s = 0.0;       // solids volume fraction of the area over the whole depth of the bed
};

// The DPM's front-layer velocity and the whole-depth solids fraction on the areas of `grid`.
std::vector<AreaReference> reference_field(const ParticleFrame& a, const ParticleFrame& b, const Box& box,
                                           double front_depth, const AreaGrid& grid);

}  // namespace mlf::piv
