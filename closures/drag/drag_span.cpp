#include "closures/drag/drag_span.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace mlf::drag {

namespace {
using Vec = std::array<double, 2>;

double cross(const Vec& o, const Vec& a, const Vec& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Andrew's monotone chain: vertices counter-clockwise, collinear points dropped. One point gives
// one vertex, collinear points the two ends of their segment.
std::vector<Vec> convex_hull(std::vector<Vec> p) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return p;
    std::vector<Vec> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
        h[k++] = p[i - 1];
    }
    h.resize(k - 1);
    return h;
}

// Distance from p to the segment ab in the plane scaled by (1/bx, 1/by).
double segment_distance(const Vec& p, const Vec& a, const Vec& b, double bx, double by) {
    const double dx = (b[0] - a[0]) / bx, dy = (b[1] - a[1]) / by;
    const double px = (p[0] - a[0]) / bx, py = (p[1] - a[1]) / by;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(px - t * dx, py - t * dy);
}

// Distance from p to the convex polygon (or point, or segment) v, in the plane scaled by
// (1/bx, 1/by). The inside test needs no scaling: positive scaling keeps the sign of a cross product.
double polygon_distance(const Vec& p, const std::vector<Vec>& v, double bx, double by) {
    if (v.size() == 1) return std::hypot((p[0] - v[0][0]) / bx, (p[1] - v[0][1]) / by);
    if (v.size() >= 3) {
        bool inside = true;
        for (std::size_t i = 0; i < v.size() && inside; ++i) inside = cross(v[i], v[(i + 1) % v.size()], p) >= 0.0;
        if (inside) return 0.0;
    }
    double d = std::numeric_limits<double>::infinity();
    const std::size_t edges = v.size() == 2 ? 1 : v.size();
    for (std::size_t i = 0; i < edges; ++i) d = std::min(d, segment_distance(p, v[i], v[(i + 1) % v.size()], bx, by));
    return d;
}
}  // namespace

double DragSpan::log10_re(double re) { return std::log10(std::max(re, kReFloor)); }

DragSpan DragSpan::box(double phi_min, double phi_max, double re_min, double re_max) {
    DragSpan s;
    s.kind_ = Kind::Box;
    s.phi_lo_ = phi_min, s.phi_hi_ = phi_max, s.re_lo_ = re_min, s.re_hi_ = re_max;
    const double y0 = log10_re(re_min), y1 = log10_re(re_max);
    s.vertices_ = {{phi_min, y0}, {phi_max, y0}, {phi_max, y1}, {phi_min, y1}};
    return s;
}

DragSpan DragSpan::hull(const std::vector<double>& phi, const std::vector<double>& re) {
    if (phi.empty() || phi.size() != re.size())
        throw InputError(fmt::format("a drag span needs the same positive number of phi and Re values (got {} and {})",
                                     phi.size(), re.size()));
    DragSpan s;
    s.kind_ = Kind::Hull;
    s.phi_ = phi, s.re_ = re;
    std::vector<Vec> pts;
    for (std::size_t i = 0; i < phi.size(); ++i) {
        if (!std::isfinite(phi[i]) || !std::isfinite(re[i]) || re[i] < 0.0)
            throw InputError(fmt::format("drag span point {} (phi = {}, Re = {}) is not a finite (phi, Re >= 0)", i + 1,
                                         phi[i], re[i]));
        pts.push_back({phi[i], log10_re(re[i])});
        if (re[i] <= kStokesRe) pts.push_back({phi[i], log10_re(0.0)});
    }
    s.vertices_ = convex_hull(pts);
    s.phi_lo_ = *std::min_element(phi.begin(), phi.end());
    s.phi_hi_ = *std::max_element(phi.begin(), phi.end());
    s.re_lo_ = *std::min_element(re.begin(), re.end());
    s.re_hi_ = *std::max_element(re.begin(), re.end());
    return s;
}

bool DragSpan::contains(double phi, double re) const {
    switch (kind_) {
        case Kind::All: return true;
        case Kind::Box: return phi >= phi_lo_ && phi <= phi_hi_ && re >= re_lo_ && re <= re_hi_;
        case Kind::Hull: return distance(phi, re, 1.0, 1.0) <= 1e-9;
    }
    return true;
}

double DragSpan::distance(double phi, double re, double b_phi, double b_log10re) const {
    if (kind_ == Kind::All) return 0.0;
    if (kind_ == Kind::Box && contains(phi, re)) return 0.0;
    return polygon_distance({phi, log10_re(re)}, vertices_, b_phi, b_log10re);
}

}  // namespace mlf::drag
