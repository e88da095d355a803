#include "piv/render.hpp"

#include <algorithm>
#include <cmath>

namespace mlf::piv {

Image blank_image(const Box& box, const Camera& camera) {
    Image im;
    im.pixel = camera.pixel;
    im.x0 = box.lo[0], im.z0 = box.lo[2];
    im.nx = std::max(1, static_cast<int>(std::ceil((box.hi[0] - box.lo[0]) / camera.pixel - 1e-9)));
    im.nz = std::max(1, static_cast<int>(std::ceil((box.hi[2] - box.lo[2]) / camera.pixel - 1e-9)));
    im.data.assign(static_cast<std::size_t>(im.nx) * im.nz, 0.0);
    return im;
}

double front_depth(const Camera& camera, double d_max) { return camera.depth > 0.0 ? camera.depth : d_max; }

Image render(const ParticleFrame& frame, const Box& box, const Camera& camera, double d_max) {
    Image im = blank_image(box, camera);
    const double depth = front_depth(camera, d_max), p = camera.pixel, w = camera.edge;
    for (std::size_t n = 0; n < frame.size(); ++n) {
        const bool front = in_front_layer(frame.x[3 * n + 1], box.lo[1], depth);
        const double b = front ? 1.0 : camera.shade;
        if (b <= 0.0) continue;
        const double cx = (frame.x[3 * n] - im.x0) / p - 0.5, cz = (frame.x[3 * n + 2] - im.z0) / p - 0.5;
        const double R = frame.r[n] / p, reach = R + 4.0 * w + 1.0;
        const int i0 = std::max(0, static_cast<int>(std::floor(cx - reach)));
        const int i1 = std::min(im.nx - 1, static_cast<int>(std::ceil(cx + reach)));
        const int j0 = std::max(0, static_cast<int>(std::floor(cz - reach)));
        const int j1 = std::min(im.nz - 1, static_cast<int>(std::ceil(cz + reach)));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                const double rho = std::hypot(i - cx, j - cz);
                const double v = b * 0.5 * (1.0 - std::tanh((rho - R) / w));
                double& px = im.at(i, j);
                px = std::max(px, v);
            }
    }
    return im;
}

}  // namespace mlf::piv
