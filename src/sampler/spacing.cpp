// Nearest-neighbour spacing statistics (normalised mean nearest-neighbour distance, as
// in the "relative radius" of Lagae & Dutré 2008), by ring search on a uniform grid.
#include "sampler/spacing.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "sampler/background_grid.hpp"

namespace tessera::sampler {

std::vector<double> nearest_neighbour_distances(const std::vector<Vec2>& points, double width, double height,
                                                bool toroidal) {
    const std::size_t n = points.size();
    std::vector<double> out(n, INFINITY);
    if (n < 2 && !toroidal) return out;
    const double cell = std::sqrt(width * height / static_cast<double>(n));  // about one point per cell
    BackgroundGrid<std::int32_t> grid(width, height, cell, toroidal);
    for (std::size_t i = 0; i < n; ++i) grid.insert(points[i].x, points[i].y, static_cast<std::int32_t>(i));
    const double reach_limit = toroidal ? std::hypot(width, height) : INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 p = points[i];
        double best2 = INFINITY;
        // Search boxes of growing half-size until the box holds a point closer than its half-size.
        for (double r = cell;; r *= 2) {
            grid.visit(p.x, p.y, r, r, [&](std::int32_t j, double sx, double sy) {
                if (static_cast<std::size_t>(j) == i && sx == 0 && sy == 0) return false;
                const double dx = points[j].x + sx - p.x, dy = points[j].y + sy - p.y;
                best2 = std::min(best2, dx * dx + dy * dy);
                return false;
            });
            if (best2 <= r * r || r > reach_limit || (!toroidal && r > std::max(width, height))) break;
        }
        out[i] = std::sqrt(best2);
    }
    return out;
}

SpacingStats spacing_stats(const std::vector<Vec2>& points, double width, double height, bool toroidal) {
    if (points.size() < 2) throw Error("spacing statistics need at least two points");
    const auto d = nearest_neighbour_distances(points, width, height, toroidal);
    SpacingStats s;
    s.min = *std::min_element(d.begin(), d.end());
    double sum = 0, sum2 = 0;
    for (double v : d) sum += v, sum2 += v * v;
    s.mean = sum / d.size();
    const double var = std::max(0.0, sum2 / d.size() - s.mean * s.mean);
    s.cv = std::sqrt(var) / s.mean;
    s.normalized_mean = s.mean / std::sqrt(width * height / static_cast<double>(points.size()));
    return s;
}

}  // namespace tessera::sampler
