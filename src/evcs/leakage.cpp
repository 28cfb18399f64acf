#include "evcs/leakage.hpp"

#include <algorithm>
#include <cmath>

namespace tessera::evcs {

PatternCounts count_patterns(const cv::Mat1b& patterns, const cv::Mat1b& cover, const cv::Mat1b& secret) {
    PatternCounts n{};
    for (int y = 0; y < patterns.rows; ++y)
        for (int x = 0; x < patterns.cols; ++x) n[cover(y, x) != 0][secret(y, x) != 0][patterns(y, x) & 15] += 1;
    return n;
}

static double plogp(double x) { return x > 0 ? x * std::log2(x) : 0.0; }

double conditional_information(const PatternCounts& n) {
    // blocks * I = sum f(n_csp) - sum f(n_cp) - sum f(n_cs) + sum f(n_c), f(x) = x log2 x.
    double total = 0, acc = 0, correction = 0;
    for (int c = 0; c < 2; ++c) {
        double n_c = 0;
        int bins_c = 0;
        std::array<double, 16> n_cp{};
        for (int s = 0; s < 2; ++s) {
            double n_cs = 0;
            int bins_cs = 0;
            for (int p = 0; p < 16; ++p) {
                acc += plogp(n[c][s][p]);
                n_cs += n[c][s][p];
                n_cp[p] += n[c][s][p];
                bins_cs += n[c][s][p] > 0;
            }
            acc -= plogp(n_cs);
            n_c += n_cs;
            correction -= std::max(bins_cs - 1, 0);
        }
        for (int p = 0; p < 16; ++p) {
            acc -= plogp(n_cp[p]);
            bins_c += n_cp[p] > 0;
        }
        acc += plogp(n_c);
        correction += std::max(bins_c - 1, 0);
        total += n_c;
    }
    if (total == 0) return 0;
    // Miller-Madow: each entropy estimate is low by (bins - 1) / (2 N ln 2).
    const double bits = acc / total + correction / (2 * total * std::log(2.0));
    return std::max(bits, 0.0);
}

std::vector<double> xlog2x_table(int n) {
    std::vector<double> t(n + 1);
    for (int i = 0; i <= n; ++i) t[i] = plogp(i);
    return t;
}

// Only the n_csp and n_cp terms of blocks * I = sum f(n_csp) - sum f(n_cp) - ... change.
static double step(const std::vector<double>& xlog2x, double x, int d) {
    const auto i = static_cast<std::size_t>(x);
    return xlog2x[i + d] - xlog2x[i];
}

double information_added(const PatternCounts& n, bool c, bool s, int p, const std::vector<double>& xlog2x) {
    return step(xlog2x, n[c][s][p], 1) - step(xlog2x, n[c][0][p] + n[c][1][p], 1);
}

double information_removed(const PatternCounts& n, bool c, bool s, int p0, const std::vector<double>& xlog2x) {
    return step(xlog2x, n[c][s][p0], -1) - step(xlog2x, n[c][0][p0] + n[c][1][p0], -1);
}

double leakage_bits(const BinaryInputs& in, const BlockShares& shares) {
    double worst = 0;
    for (const cv::Mat1b& secret : in.secrets) {
        worst = std::max(worst, conditional_information(count_patterns(shares.common, in.common, secret)));
        for (std::size_t i = 0; i < in.covers.size(); ++i)
            worst = std::max(worst, conditional_information(count_patterns(shares.shares[i], in.covers[i], secret)));
    }
    return worst;
}

}  // namespace tessera::evcs
