// Ostromoukhov, "A Simple and Efficient Error-Diffusion Algorithm", SIGGRAPH 2001: three-tap
// error diffusion whose weights depend on the input level (table in ostromoukhov_table.hpp),
// serpentine scan. Thesis §5.3.2 uses it to halftone grey and colour inputs. Zhou and Fang
// (SIGGRAPH 2003) keep the scheme and change the weights and the threshold.
#include "evcs/halftone.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "evcs/ostromoukhov_table.hpp"
#include "evcs/zhou_fang_table.hpp"

namespace tessera::evcs {

namespace {

struct Weights {
    float right, down_behind, down;  // normalised
};

// Serpentine three-tap error diffusion. weights(level) and threshold(level) are looked up by
// the pixel's input level (0..255); error that would leave the image is dropped.
template <class WeightsOf, class ThresholdOf>
cv::Mat1b diffuse(const cv::Mat1f& grey, WeightsOf weights, ThresholdOf threshold) {
    const int w = grey.cols, h = grey.rows;
    cv::Mat1b out(h, w);
    // Two rows of accumulated error (current and next) suffice for a three-tap kernel; they
    // are offset by one so that out-of-image neighbours land in padding.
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
            const int level = std::clamp(static_cast<int>(std::lround(v * 255.f)), 0, 255);
            const float p = v + cur[x + 1];
            const std::uint8_t q = p >= threshold(level) ? 1 : 0;
            o[x] = q;
            const float e = p - q;
            const Weights wt = weights(level);
            cur[x + 1 + step] += e * wt.right;
            next[x + 1 - step] += e * wt.down_behind;
            next[x + 1] += e * wt.down;
        }
        std::swap(cur, next);
    }
    return out;
}

}  // namespace

cv::Mat1b halftone_ostromoukhov(const cv::Mat1f& grey) {
    std::array<Weights, 256> table;
    for (int level = 0; level < 256; ++level) {
        const DiffusionWeights d = ostromoukhov_weights(level);
        const float sum = static_cast<float>(d.right + d.down_behind + d.down);
        table[level] = {d.right / sum, d.down_behind / sum, d.down / sum};
    }
    return diffuse(
        grey, [&](int level) { return table[level]; }, [](int) { return 0.5f; });
}

ZhouFangLevel zhou_fang_level(int level) {
    const int l = level > 127 ? 255 - level : level;
    ZhouFangLevel out{};
    for (std::size_t i = 1; i < kZhouFangWeights.size(); ++i)
        if (l <= kZhouFangWeights[i].level) {
            const ZhouFangKey &a = kZhouFangWeights[i - 1], &b = kZhouFangWeights[i];
            const double t = static_cast<double>(l - a.level) / (b.level - a.level);
            out.right = a.right + t * (b.right - a.right);
            out.down_behind = a.down_behind + t * (b.down_behind - a.down_behind);
            out.down = a.down + t * (b.down - a.down);
            break;
        }
    for (std::size_t i = 1; i < kZhouFangStrength.size(); ++i)
        if (l <= kZhouFangStrength[i].level) {
            const StrengthKey &a = kZhouFangStrength[i - 1], &b = kZhouFangStrength[i];
            out.strength = a.strength + (b.strength - a.strength) * (l - a.level) / (b.level - a.level);
            break;
        }
    return out;
}

cv::Mat1b halftone_zhou_fang(const cv::Mat1f& grey, Rng& rng) {
    std::array<Weights, 256> table;
    std::array<float, 256> strength;
    for (int level = 0; level < 256; ++level) {
        const ZhouFangLevel z = zhou_fang_level(level);
        table[level] = {static_cast<float>(z.right), static_cast<float>(z.down_behind), static_cast<float>(z.down)};
        strength[level] = static_cast<float>(z.strength);
    }
    // The threshold rises by up to half the range, scaled by the level's strength.
    return diffuse(
        grey, [&](int level) { return table[level]; },
        [&](int level) { return 0.5f + 0.5f * static_cast<float>(rng.uniform()) * strength[level]; });
}

}  // namespace tessera::evcs
