#include "evcs/evcs.hpp"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

using namespace tessera::evcs;

static cv::Mat1b disc(int w, int h, int cx, int cy, int r) {
    cv::Mat1b m(h, w, std::uint8_t(1));
    cv::circle(m, {cx, cy}, r, cv::Scalar(0), cv::FILLED);
    return m;
}

static cv::Mat1b bars(int w, int h, bool vertical) {
    cv::Mat1b m(h, w);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) m(y, x) = ((vertical ? x : y) / 6) % 2;
    return m;
}

static double correlation(const cv::Mat& a, const cv::Mat& b) {
    cv::Mat fa, fb;
    a.convertTo(fa, CV_64F);
    b.convertTo(fb, CV_64F);
    cv::Scalar ma, sa, mb, sb;
    cv::meanStdDev(fa, ma, sa);
    cv::meanStdDev(fb, mb, sb);
    return (fa - ma[0]).dot(fb - mb[0]) / (fa.total() * sa[0] * sb[0]);
}

TEST_CASE("three shares around one common share obey the table and reveal their secrets") {
    const int w = 48, h = 40;
    BinaryInputs in;
    in.common = bars(w, h, true);
    in.covers = {disc(w, h, 20, 20, 12), bars(w, h, false), disc(w, h, 30, 15, 9)};
    in.secrets = {bars(w, h, false), disc(w, h, 24, 20, 15), bars(w, h, true)};
    tessera::Rng rng(7);
    const BlockShares out = encode_evcs(in, rng);
    REQUIRE(obeys_lut(in, out));
    const cv::Mat1b common = expand_blocks(out.common);
    for (std::size_t i = 0; i < 3; ++i) {
        const cv::Mat1b stacked = stack_sheets(common, expand_blocks(out.shares[i]));
        cv::Mat stacked_f, blurred;
        stacked.convertTo(stacked_f, CV_32F);
        cv::resize(stacked_f, blurred, {w, h}, 0, 0, cv::INTER_AREA);
        // Every block is exactly 1/4 or 0 white, so the block means are the secret itself.
        CHECK(correlation(blurred, in.secrets[i]) == Approx(1.0));
        CHECK(std::abs(correlation(blurred, in.covers[i])) < 0.3);
    }
}

TEST_CASE("encoding is reproducible from the seed and varies with it") {
    BinaryInputs in{bars(16, 16, true), {bars(16, 16, false)}, {disc(16, 16, 8, 8, 5)}};
    tessera::Rng a(1), b(1), c(2);
    const BlockShares x = encode_evcs(in, a), y = encode_evcs(in, b), z = encode_evcs(in, c);
    CHECK(cv::countNonZero(x.common != y.common) == 0);
    CHECK(cv::countNonZero(x.shares[0] != y.shares[0]) == 0);
    CHECK(cv::countNonZero(x.common != z.common) > 0);
}

TEST_CASE("inputs of different sizes are refused") {
    BinaryInputs in{bars(16, 16, true), {bars(16, 18, false)}, {disc(16, 16, 8, 8, 5)}};
    tessera::Rng rng(1);
    CHECK_THROWS(encode_evcs(in, rng));
}
