#include "evcs/leakage.hpp"

#include <catch2/catch.hpp>

using namespace tessera::evcs;

TEST_CASE("information of a pattern that copies the secret is one bit; of an independent one, zero") {
    cv::Mat1b cover(64, 64, std::uint8_t(1)), secret(64, 64), copy(64, 64), random(64, 64);
    cv::randu(secret, 0, 2);
    cv::randu(random, 0, 16);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) copy(y, x) = secret(y, x) ? 3 : 12;
    CHECK(conditional_information(count_patterns(copy, cover, secret)) == Approx(1.0).margin(0.01));
    CHECK(conditional_information(count_patterns(random, cover, secret)) < 0.01);
}

TEST_CASE("information added and removed agree with recounting") {
    cv::Mat1b cover(20, 20), secret(20, 20), patterns(20, 20);
    cv::randu(cover, 0, 2);
    cv::randu(secret, 0, 2);
    cv::randu(patterns, 0, 16);
    for (int y = 0; y < 20; ++y) secret(y, 3) = 1;  // some structure
    PatternCounts n = count_patterns(patterns, cover, secret);
    const auto table = xlog2x_table(401);
    const bool c = cover(5, 7) != 0, s = secret(5, 7) != 0;
    const int p0 = patterns(5, 7), p = (p0 + 5) % 16;
    const double predicted = information_added(n, c, s, p, table) + information_removed(n, c, s, p0, table);
    // blocks * I without the bias correction, from the definition.
    auto raw = [](const cv::Mat1b& pat, const cv::Mat1b& cov, const cv::Mat1b& sec) {
        const PatternCounts m = count_patterns(pat, cov, sec);
        double acc = 0;
        auto f = [](double x) { return x > 0 ? x * std::log2(x) : 0.0; };
        for (int cc = 0; cc < 2; ++cc)
            for (int pp = 0; pp < 16; ++pp) {
                acc += f(m[cc][0][pp]) + f(m[cc][1][pp]) - f(m[cc][0][pp] + m[cc][1][pp]);
            }
        return acc;  // plus terms that do not depend on the patterns
    };
    cv::Mat1b moved = patterns.clone();
    moved(5, 7) = static_cast<std::uint8_t>(p);
    CHECK(raw(moved, cover, secret) - raw(patterns, cover, secret) == Approx(predicted).margin(1e-9));
}
