// Seeded random number generator passed explicitly to every random choice.
// xoshiro256** seeded through splitmix64: the same seed gives the same stream on every
// platform and standard library (std:: distributions are implementation-defined).
#pragma once
#include <cstdint>

namespace tessera {

class Rng {
public:
    explicit Rng(std::uint64_t seed);
    std::uint64_t next();
    double uniform();                        // [0, 1)
    double uniform(double lo, double hi);    // [lo, hi)
    std::uint64_t below(std::uint64_t n);    // [0, n), unbiased; n > 0
    double normal();                         // standard normal (Box–Muller)
    // An independent stream derived from this generator's seed and a label, so that
    // sections of a job do not shift each other's random numbers.
    Rng derive(std::uint64_t label) const;

private:
    std::uint64_t s_[4];
    std::uint64_t seed_;
};

}  // namespace tessera
