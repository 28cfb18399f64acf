// thesis §3.3.1 and appendix A.1, Algorithm 4 (BuildRMatrix, after Wei 2010): the
// inter-class distance matrix r of a multi-class blue-noise set and its normalised form
// r^scale = r / min(r) that scales proxies in the conflict metric (eq. 3.1, 3.2).
#pragma once
#include <vector>

#include "sampler/types.hpp"

namespace tessera::sampler {

struct RMatrix {
    std::vector<std::vector<double>> r;      // eq. 3.1
    std::vector<std::vector<double>> scale;  // eq. 3.2: r / min(r), so its smallest entry is 1
};

// Algorithm 4. Classes with equal r_i (relative difference below 1e-9) form one
// priority group. Throws tessera::Error if r_diag is empty or holds a value <= 0.
RMatrix build_r_matrix(const std::vector<double>& r_diag);

// The per-class r_i implied by the requested ratios: the fill rate of eq. 3.8 gives
// N_i proportional to 1 / r_i^2, so r_i = 1 / sqrt(ratio_i) makes N_i proportional to ratio_i.
std::vector<double> r_diag_from_ratios(const std::vector<ClassParams>& classes);

}  // namespace tessera::sampler
