#include "evcs/alignment.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <stdexcept>

namespace tessera::evcs {

namespace {

constexpr int kPad = 3;  // the largest whole-subpixel offset
constexpr int kBandRows = 64;  // subpixel rows summed (or preview rows made) at a time

// Light weights of the planes: one plane (K) is grey; C, M, Y take away R, G, B (luma).
std::vector<double> plane_weights(std::size_t planes) {
    if (planes == 1) return {1.0};
    return {0.299, 0.587, 0.114};
}

// floor(d / k) and the remainder in [0, k).
std::pair<int, int> split_shift(int d, int k) {
    int q = d / k, r = d % k;
    if (r < 0) r += k, q -= 1;
    return {q, r};
}

// The share of a subpixel's dots that sees offset (q + a, q' + b) under a shift of remainders
// (rx, ry) dots: k - r of every k dots per axis see q, the last r see q + 1.
double area_weight(int a, int b, int rx, int ry, int k) {
    return (a ? rx : k - rx) * static_cast<double>(b ? ry : k - ry) / (static_cast<double>(k) * k);
}

cv::Mat1b padded_clear(const cv::Mat1b& plane) {
    cv::Mat1b out;
    cv::copyMakeBorder(plane, out, kPad, kPad, kPad, kPad, cv::BORDER_CONSTANT, cv::Scalar(1));
    return out;
}

// Source index and weight of the second tap of output i of a bilinear 2x upscale of n samples,
// as cv::resize (INTER_LINEAR) places them: output i sits at (i + 0.5) / 2 - 0.5, taps clamped.
void taps(int i, int n, int& first, int& second, float& weight) {
    first = i / 2 - (i % 2 == 0);
    second = first + 1;
    weight = i % 2 == 0 ? 0.75f : 0.25f;
    first = std::clamp(first, 0, n - 1);
    second = std::clamp(second, 0, n - 1);
}

// Rows [y0, y1) of the secret scaled to the sheet's size (twice its own), bilinear: a band at a
// time, the whole would be 16 bytes per input pixel.
cv::Mat1f upscaled_rows(const cv::Mat1f& secret, int y0, int y1) {
    cv::Mat1f out(y1 - y0, 2 * secret.cols);
    for (int y = y0; y < y1; ++y) {
        int a, b;
        float wy;
        taps(y, secret.rows, a, b, wy);
        for (int x = 0; x < out.cols; ++x) {
            int c, d;
            float wx;
            taps(x, secret.cols, c, d, wx);
            out(y - y0, x) = (1 - wy) * ((1 - wx) * secret(a, c) + wx * secret(a, d)) +
                             wy * ((1 - wx) * secret(b, c) + wx * secret(b, d));
        }
    }
    return out;
}

}  // namespace

const std::vector<cv::Point>& shift_directions() {
    static const std::vector<cv::Point> dirs = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
    return dirs;
}

StackAlignment::StackAlignment(const SheetPlanes& key, const SheetPlanes& picture, const cv::Mat1f& secret) {
    if (key.size() != picture.size() || key.empty() || key[0].size() != picture[0].size() ||
        key[0].cols != 2 * secret.cols || key[0].rows != 2 * secret.rows)
        throw std::invalid_argument("stack alignment: sheets and secret do not match");
    const std::vector<double> weights = plane_weights(key.size());
    const int w = key[0].cols, h = key[0].rows;
    std::vector<cv::Mat1b> padded;
    for (const cv::Mat1b& p : picture) padded.push_back(padded_clear(p));
    // The light of every whole-subpixel offset (u, v): picture(p - (u, v)) under key(p), a band
    // of rows at a time (36 offsets of the whole sheet as floats would be 576 bytes per input pixel).
    std::vector<double> sum(kSpan * kSpan, 0), squares(kSpan * kSpan, 0), with_secret(kSpan * kSpan, 0);
    double tone_sum = 0, tone_squares = 0;
    cv::Mat1f light;
    for (int y0 = 0; y0 < h; y0 += kBandRows) {
        const int y1 = std::min(h, y0 + kBandRows);
        const cv::Mat1f band_tone = upscaled_rows(secret, y0, y1);
        tone_sum += cv::sum(band_tone)[0];
        tone_squares += band_tone.dot(band_tone);
        for (int v = kLo; v <= kHi; ++v)
            for (int u = kLo; u <= kHi; ++u) {
                light = cv::Mat1f::zeros(y1 - y0, w);
                for (std::size_t c = 0; c < key.size(); ++c) {
                    const float weight = static_cast<float>(weights[c]);
                    for (int y = y0; y < y1; ++y) {
                        float* out = light[y - y0];
                        const std::uint8_t* kr = key[c][y];
                        const std::uint8_t* pr = padded[c][y - v + kPad] - u + kPad;
                        for (int x = 0; x < w; ++x) out[x] += weight * static_cast<float>(kr[x] & pr[x]);
                    }
                }
                const int t = index(u, v);
                sum[t] += cv::sum(light)[0];
                squares[t] += light.dot(light);
                with_secret[t] += light.dot(band_tone);
            }
    }
    const double n = static_cast<double>(w) * h;
    mean_secret_ = tone_sum / n;
    var_secret_ = tone_squares / n - mean_secret_ * mean_secret_;
    for (std::size_t t = 0; t < sum.size(); ++t) {
        mean_.push_back(sum[t] / n);
        square_.push_back(squares[t] / n);
        with_secret_.push_back(with_secret[t] / n);
    }
}

double StackAlignment::correlation(int dx, int dy, int k) const {
    if (k < 1 || std::abs(dx) > 2 * k || std::abs(dy) > 2 * k)
        throw std::invalid_argument("stack alignment: shift beyond two subpixels");
    const auto [qx, rx] = split_shift(dx, k);
    const auto [qy, ry] = split_shift(dy, k);
    // Each dot sees one of four offsets: the weighted sums are the moments over all dots.
    double mean = 0, square = 0, with_secret = 0;
    for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a) {
            const double wt = area_weight(a, b, rx, ry, k);
            const int t = index(qx + a, qy + b);
            mean += wt * mean_[t];
            square += wt * square_[t];
            with_secret += wt * with_secret_[t];
        }
    const double var = square - mean * mean;
    if (var <= 1e-15 || var_secret_ <= 0) return 0;
    return (with_secret - mean * mean_secret_) / std::sqrt(var * var_secret_);
}

int StackAlignment::tolerance_dots(int k) const {
    const double half = 0.5 * correlation(0, 0, k);
    if (half <= 0) return 0;
    for (int d = 1; d <= 2 * k; ++d)
        for (const cv::Point& dir : shift_directions())
            if (correlation(d * dir.x, d * dir.y, k) < half) return d - 1;
    return 2 * k;
}

AlignmentFigures StackAlignment::figures(int k) const {
    AlignmentFigures f;
    f.dots_per_subpixel = k;
    f.aligned = correlation(0, 0, k);
    for (int d = 1; d <= 2 * k; ++d)
        for (const cv::Point& dir : shift_directions())
            f.shifts.push_back({d * dir.x, d * dir.y, correlation(d * dir.x, d * dir.y, k)});
    f.tolerance_dots = tolerance_dots(k);
    return f;
}

Image shifted_stack_preview(const SheetPlanes& key, const SheetPlanes& picture, int dx, int dy, int k) {
    const auto [qx, rx] = split_shift(dx, k);
    const auto [qy, ry] = split_shift(dy, k);
    if (std::abs(qx) > kPad - 1 || std::abs(qy) > kPad - 1) throw std::invalid_argument("preview shift too large");
    Image out(key[0].cols, key[0].rows, 3);
    // A band of rows at a time: the light of a whole plane as floats would be 4 bytes a subpixel.
    for (std::size_t c = 0; c < key.size(); ++c) {
        const cv::Mat1b pic = padded_clear(picture[c]);
        for (int y0 = 0; y0 < out.height; y0 += kBandRows) {
            const int rows = std::min(out.height - y0, kBandRows);
            const cv::Mat1b band_key = key[c].rowRange(y0, y0 + rows);
            cv::Mat1f l = cv::Mat1f::zeros(band_key.size());
            for (int b = 0; b < 2; ++b)
                for (int a = 0; a < 2; ++a) {
                    const double wt = area_weight(a, b, rx, ry, k);
                    if (wt == 0) continue;
                    const cv::Mat1b moved = pic(cv::Rect(kPad - qx - a, kPad - qy - b + y0, band_key.cols, rows));
                    cv::Mat1f both;
                    cv::Mat1b(band_key & moved).convertTo(both, CV_32F, wt);
                    l += both;
                }
            cv::Mat1b light;
            l.convertTo(light, CV_8U, 255.0);
            // Grey: one plane into R, G and B; colour: no cyan ink leaves red light, and so on.
            for (int y = 0; y < rows; ++y)
                for (int x = 0; x < out.width; ++x)
                    for (std::size_t ch = 0; ch < 3; ++ch)
                        if (key.size() == 1 || ch == c) out.at(x, y0 + y)[ch] = light(y, x);
        }
    }
    return out;
}

}  // namespace tessera::evcs
