// Exact ellipse–ellipse overlap (Perram & Wertheim, J. Comput. Phys. 58, 1985), in closed
// form for 2-D (see proxy_kernels.hpp). Not in the thesis, whose metric (eq. 3.5) only
// approximates the proxies and can let them overlap; the sampler uses it to reject such trials.
#include "sampler/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sampler/background_grid.hpp"
#include "sampler/proxy_kernels.hpp"

namespace tessera::sampler {

static kernel::Shape shape_of(const Sample& s, double k) {
    return kernel::shape(k * s.a, k * s.b, std::cos(s.angle_rad), std::sin(s.angle_rad));
}

bool proxies_overlap(const Sample& p, const Sample& q, Vec2 offset) {
    return kernel::ellipses_overlap(q.p.x + offset.x - p.p.x, q.p.y + offset.y - p.p.y, shape_of(p, 1), shape_of(q, 1));
}

double separation_factor(const Sample& p, const Sample& q, Vec2 offset) {
    const double rx = q.p.x + offset.x - p.p.x, ry = q.p.y + offset.y - p.p.y;
    const double dist = std::hypot(rx, ry);
    // The factor lies between the inscribed- and circumscribed-circle bounds.
    double lo = dist / (std::max(p.a, p.b) + std::max(q.a, q.b));
    double hi = dist / (std::min(p.a, p.b) + std::min(q.a, q.b));
    while (hi - lo > 1e-12 * hi) {
        const double mid = 0.5 * (lo + hi);
        if (kernel::ellipses_overlap(rx, ry, shape_of(p, mid), shape_of(q, mid)))
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

}  // namespace tessera::sampler

namespace tessera::sampler {

std::size_t count_overlapping_pairs(const std::vector<Sample>& samples, const Domain& domain, double tolerance_mm) {
    if (samples.empty()) return 0;
    double reach = 0;  // no overlap beyond a centre distance of twice the largest semi-axis
    for (const auto& s : samples) reach = std::max({reach, s.a, s.b});
    reach *= 2;
    std::vector<Sample> shrunk = samples;
    for (auto& s : shrunk) s.a = std::max(0.0, s.a - tolerance_mm / 2), s.b = std::max(0.0, s.b - tolerance_mm / 2);
    BackgroundGrid<std::int32_t> grid(domain.width, domain.height, std::max(reach, 1e-9), domain.toroidal);
    for (std::size_t i = 0; i < samples.size(); ++i) grid.insert(samples[i].p.x, samples[i].p.y, static_cast<std::int32_t>(i));
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < shrunk.size(); ++i) {
        const Sample& p = shrunk[i];
        grid.visit(p.p.x, p.p.y, reach, reach, [&](std::int32_t j, double sx, double sy) {
            // Count each pair once (j > i); a sample meets itself only as a shifted image.
            const bool self_image = static_cast<std::size_t>(j) == i && (sx != 0 || sy != 0);
            if ((static_cast<std::size_t>(j) > i || self_image) && proxies_overlap(p, shrunk[j], {sx, sy})) ++pairs;
            return false;
        });
    }
    return pairs;
}

}  // namespace tessera::sampler
