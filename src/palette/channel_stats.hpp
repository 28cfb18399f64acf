// Per-channel statistics of a palette's colours in one colour space: the "basic features"
// of O'Donovan et al. 2011 kept by the thesis (appendix B.2, BF): mean, standard deviation
// (sample, n-1, as in the 2011 code; 0 for a single colour), median, max, min, max-min.
#pragma once
#include <array>

namespace tessera::palette {

using Point3 = std::array<double, 3>;

constexpr int kChannelStatCount = 6;  // per channel

// out[s*3 + d] for statistic s (mean, std, median, max, min, range) of channel d.
void channel_stats(const Point3* points, int n, double* out);

}  // namespace tessera::palette
