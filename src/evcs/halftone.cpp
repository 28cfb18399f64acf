// Ostromoukhov, "A Simple and Efficient Error-Diffusion Algorithm", SIGGRAPH 2001: three-tap
// error diffusion whose weights depend on the input level (table in ostromoukhov_table.hpp),
// serpentine scan. Thesis §5.3.2 uses it to halftone grey and colour inputs.
#include "evcs/halftone.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "evcs/ostromoukhov_table.hpp"

namespace tessera::evcs {

cv::Mat1b halftone_ostromoukhov(const cv::Mat1f& grey) {
    const int w = grey.cols, h = grey.rows;
    cv::Mat1b out(h, w);
    // Two rows of accumulated error (current and next) suffice for a three-tap kernel.
    std::vector<float> cur(w + 2, 0.f), next(w + 2, 0.f);
    for (int y = 0; y < h; ++y) {
        const bool reverse = (y % 2) == 1;
        const int step = reverse ? -1 : 1;
        const float* in = grey[y];
        std::uint8_t* o = out[y];
        std::fill(next.begin(), next.end(), 0.f);
        for (int i = 0; i < w; ++i) {
            const int x = reverse ? w - 1 - i : i;
            const float v = in[x];
            const float p = v + cur[x + 1];
            const std::uint8_t q = p >= 0.5f ? 1 : 0;
            o[x] = q;
            const float e = p - q;
            const int level = std::clamp(static_cast<int>(std::lround(v * 255.f)), 0, 255);
            const DiffusionWeights wt = ostromoukhov_weights(level);
            const float unit = e / static_cast<float>(wt.right + wt.down_behind + wt.down);
            // Indices are offset by one so that the out-of-image neighbours land in padding.
            cur[x + 1 + step] += unit * wt.right;
            next[x + 1 - step] += unit * wt.down_behind;
            next[x + 1] += unit * wt.down;
        }
        std::swap(cur, next);
    }
    return out;
}

}  // namespace tessera::evcs
