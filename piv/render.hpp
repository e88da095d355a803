#pragma once
// Virtual camera: a particle snapshot as a grey-scale image of the front wall. Pixel (i, j) is
// column i along x and row j along z, row 0 at the bottom of the box (z = z_min), centre at
// (x_min + (i + ½)p, z_min + (j + ½)p) with p the pixel size [m/px]; the magnification of eq. 8
// of Deen et al. (2006, Chem. Eng. Sci. 62, 28-44) is M = 1/p [px/m].
//
// Each particle is a disc of its own radius R (in px) with a smooth edge:
//   I(ρ) = b · ½ (1 − tanh((ρ − R)/w)),
// ρ the pixel centre's distance from the particle centre, w the edge width [px], and b its
// brightness: 1 for the front layer (centre within `depth` of the wall y = y_min, default one
// diameter) and `shade` for the particles behind it, which the front layer hides (the image
// takes the brightest particle at each pixel). The three grey levels play the bright, shaded and
// dark pixels of the digital image analysis (DIA, eq. 10 of Deen et al. 2006).
#include <vector>

#include "piv/frames.hpp"

namespace mlf::piv {

struct Camera {
    double pixel = 2.5e-4;   // pixel size [m/px]
    double depth = 0.0;      // front layer: centre within this distance of the front wall [m]; 0: one diameter
    double shade = 0.4;      // brightness of the particles behind the front layer (0: invisible)
    double edge = 0.5;       // edge width w [px]
};

struct Image {
    int nx = 0, nz = 0;
    double pixel = 0.0, x0 = 0.0, z0 = 0.0;  // pixel size and the box corner (x_min, z_min) [m]
    std::vector<double> data;                // [row j][column i], values 0..1
    double at(int i, int j) const { return data[static_cast<std::size_t>(j) * nx + i]; }
    double& at(int i, int j) { return data[static_cast<std::size_t>(j) * nx + i]; }
};

// The image size of `box` at `camera.pixel` (columns, rows; at least one each).
Image blank_image(const Box& box, const Camera& camera);
// The front-layer depth [m] the camera uses for particles of diameter `d_max`.
double front_depth(const Camera& camera, double d_max);
// True if the particle of centre depth y and radius r is in the front layer.
inline bool in_front_layer(double y, double y_wall, double depth) { return y - y_wall < depth; }

Image render(const ParticleFrame& frame, const Box& box, const Camera& camera, double d_max);

}  // namespace mlf::piv
