// thesis §3.2–3.3, Algorithms 1 and 2: multi-class anisotropic blue-noise sampling of
// element proxies in a (toroidal) rectangle. Include this header for the whole sampler API.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "core/rng.hpp"
#include "sampler/metric.hpp"
#include "sampler/overlap.hpp"
#include "sampler/r_matrix.hpp"
#include "sampler/types.hpp"

namespace tessera::sampler {

struct Options {
    int k = 30;  // attempts per active sample before it retires (Algorithm 1)
    // Called now and then (every 4096 acceptances, and once at the end) with the count so far.
    std::function<void(std::size_t accepted)> progress;
    // Bad input guard: sample() throws tessera::Error when the domain could hold more
    // proxies than this (estimated from the smallest proxy's area).
    std::size_t max_samples = 20'000'000;
};

// Distributes proxies of the given classes over the domain. The result is in acceptance
// order and depends only on the arguments and the generator's state. Class counts follow
// the ratios (fill-rate class choice, eq. 3.8); no two raw proxies overlap, across the
// tile's edges and corners too when the domain is toroidal. A non-toroidal domain keeps
// proxy centres inside it (proxies may cross its border). Throws tessera::Error on bad
// parameters (no classes, sizes or ratios <= 0, spacing < 1, empty domain) and when not
// one element fits (a toroidal tile smaller than the first class's exclusion zone).
std::vector<Sample> sample(const Domain& domain, const std::vector<ClassParams>& classes, Rng& rng,
                           const Options& options = {});

}  // namespace tessera::sampler
