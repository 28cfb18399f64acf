// Mixed sizes 1:10 (sampler.cpp, the samples held back by the share tolerance): small
// elements fill the tile up to their spacing rule everywhere, the gaps beside the big ones
// included. The free area, where one more small element would fit (metric exclusion of
// metric.hpp to every sample, raw proxies disjoint), was 1.3-1.4 % of the tile for seeds
// 102 and 103 when such samples retired, in holes of several mm beside the big motifs;
// 0.05-0.06 % since (8 seeds: at most 0.064 %).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sampler/metric.hpp"
#include "sampler/r_matrix.hpp"
#include "sampler/sampler.hpp"

using namespace tessera::sampler;

namespace {

ClassParams circle(double r, double ratio) {
    ClassParams c;
    c.a = c.b = r, c.ratio = ratio;
    return c;
}

// The share of a grid of points, 0.1 mm apart, at which a small (class 0) circle fits:
// farther from every sample of class j than their centre distance limit under the
// straight repeat (side x side).
double free_area_for_small(const std::vector<Sample>& samples, const std::vector<ClassParams>& classes, double side) {
    const RMatrix rm = build_r_matrix(r_diag_from_ratios(classes));
    std::vector<double> limit;
    for (int j = 0; j < static_cast<int>(classes.size()); ++j)
        limit.push_back(std::max(metric_axes(0, j, rm, classes).x, classes[0].a + classes[j].a));
    const double reach = *std::max_element(limit.begin(), limit.end());
    const int g = static_cast<int>(side / reach);  // cells at least `reach` wide: 3 x 3 of them hold every neighbour
    const double cell = side / g;
    std::vector<std::vector<const Sample*>> grid(static_cast<std::size_t>(g) * g);
    for (const Sample& s : samples)
        grid[static_cast<std::size_t>(std::min(g - 1, int(s.p.y / cell))) * g + std::min(g - 1, int(s.p.x / cell))]
            .push_back(&s);
    const auto wrap = [&](double d) { return d - side * std::round(d / side); };
    const int n = static_cast<int>(side / 0.1);
    long free = 0;
    for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix) {
            const double x = (ix + 0.5) * side / n, y = (iy + 0.5) * side / n;
            const int cx = std::min(g - 1, int(x / cell)), cy = std::min(g - 1, int(y / cell));
            bool fits = true;
            for (int dy = -1; dy <= 1 && fits; ++dy)
                for (int dx = -1; dx <= 1 && fits; ++dx)
                    for (const Sample* q : grid[static_cast<std::size_t>((cy + dy + g) % g) * g + (cx + dx + g) % g]) {
                        const double ox = wrap(q->p.x - x), oy = wrap(q->p.y - y);
                        if (ox * ox + oy * oy < limit[q->cls] * limit[q->cls]) {
                            fits = false;
                            break;
                        }
                    }
            free += fits;
        }
    return static_cast<double>(free) / (static_cast<double>(n) * n);
}

}  // namespace

TEST_CASE("mixed sizes 1:10 leave no gap a small element would fit beside the big ones", "[sampler][quality]") {
    const double side = 100;
    const std::vector<ClassParams> classes = {circle(0.2, 100), circle(2, 1)};
    for (const std::uint64_t seed : {102, 103}) {
        tessera::Rng rng(seed);
        const std::vector<Sample> samples = sample(straight_repeat(side, side), classes, rng);
        const double free = free_area_for_small(samples, classes, side);
        INFO("seed " << seed << ": free area " << free);
        CHECK(free < 0.002);  // measured 0.0006 (0.013-0.014 before)
        // The shares still follow the ratios: the held-back samples only fill gaps.
        std::size_t big = 0;
        for (const Sample& s : samples) big += s.cls == 1;
        const double share = static_cast<double>(big) / samples.size();
        INFO("big share " << share * 101 << " of its ratio");
        CHECK(std::abs(share / (1.0 / 101) - 1) < 0.06);
    }
}
