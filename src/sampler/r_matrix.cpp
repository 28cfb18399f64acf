// thesis appendix A.1, Algorithm 4 (BuildRMatrix). Same as the thesis, except that it
// returns both r and r^scale (the thesis returns only r^scale) so that both equations
// 3.1 and 3.2 can be checked.
#include "sampler/r_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace tessera::sampler {

RMatrix build_r_matrix(const std::vector<double>& r_diag) {
    const std::size_t c = r_diag.size();
    if (c == 0) throw Error("the r-matrix needs at least one class");
    for (double r : r_diag)
        if (!(r > 0) || !std::isfinite(r)) throw Error("every class distance r_i must be positive and finite");

    RMatrix m;
    m.r.assign(c, std::vector<double>(c, 0.0));
    for (std::size_t i = 0; i < c; ++i) m.r[i][i] = r_diag[i];

    // Priority groups in order of decreasing r_i; a stable sort keeps class order inside a group.
    std::vector<std::size_t> order(c);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return r_diag[i] > r_diag[j]; });

    std::vector<std::size_t> processed;  // C: classes of the groups handled so far
    double density = 0;                  // D: sum of 1 / r_i^2 over C
    for (std::size_t g = 0; g < c;) {
        std::size_t end = g + 1;  // the group is order[g, end)
        while (end < c && std::abs(r_diag[order[end]] - r_diag[order[g]]) <= 1e-9 * r_diag[order[g]]) ++end;
        for (std::size_t k = g; k < end; ++k) {
            processed.push_back(order[k]);
            density += 1.0 / (r_diag[order[k]] * r_diag[order[k]]);
        }
        const double r_ij = 1.0 / std::sqrt(density);
        for (std::size_t k = g; k < end; ++k)
            for (std::size_t j : processed)
                if (j != order[k]) m.r[order[k]][j] = m.r[j][order[k]] = r_ij;
        g = end;
    }

    double r_min = m.r[0][0];
    for (const auto& row : m.r) r_min = std::min(r_min, *std::min_element(row.begin(), row.end()));
    m.scale = m.r;
    for (auto& row : m.scale)
        for (double& v : row) v /= r_min;
    return m;
}

std::vector<double> r_diag_from_ratios(const std::vector<ClassParams>& classes) {
    std::vector<double> r;
    r.reserve(classes.size());
    for (const auto& c : classes) {
        if (!(c.ratio > 0) || !std::isfinite(c.ratio)) throw Error("every class ratio must be positive and finite");
        r.push_back(1.0 / std::sqrt(c.ratio));
    }
    return r;
}

}  // namespace tessera::sampler
