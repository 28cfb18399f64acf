#include "evcs/magic_sheet.hpp"

#include <catch2/catch.hpp>

#include "evcs/quality.hpp"
#include "test_images.hpp"

using namespace tessera::evcs;

namespace {

cv::Mat1f luma_of(const cv::Mat& image) { return input_plane(image, kLuma); }

cv::Mat1f stack_luma(const SheetPlanes& planes) {
    cv::Mat1f sum(planes[0].size(), 0.f);
    const float w3[] = {0.299f, 0.587f, 0.114f};
    for (std::size_t c = 0; c < planes.size(); ++c) sum += sheet_tone(planes[c]) * (planes.size() == 1 ? 1.f : w3[c]);
    return blur_sheet(sum);
}

double correlation(const cv::Mat1f& a, const cv::Mat1f& b) {
    cv::Scalar ma, sa, mb, sb;
    cv::meanStdDev(a, ma, sa);
    cv::meanStdDev(b, mb, sb);
    return cv::Mat1f(a - ma[0]).dot(cv::Mat1f(b - mb[0])) / (a.total() * sa[0] * sb[0]);
}

}  // namespace

TEST_CASE("every stacked secret is recognisable, in every mode, with and without optimisation") {
    for (SheetMode mode : {SheetMode::binary, SheetMode::gray, SheetMode::color})
        for (bool optimise : {false, true}) {
            INFO(name_of(kSheetModeNames, mode) << (optimise ? " optimised" : ""));
            const MagicSheetInputs in = test::small_set(mode, {72, 64});
            const MagicSheetSet set = make_magic_sheets(in, optimise, OptimiseOptions{}, tessera::Rng(11));
            REQUIRE(set.sheets.size() == 3);
            REQUIRE(set.alignment.size() == 2);
            for (const SheetPlanes& sheet : set.sheets) {
                CHECK(sheet.size() == (mode == SheetMode::color ? 3u : 1u));
                CHECK(sheet[0].size() == cv::Size(144, 128));
            }
            for (int i = 0; i < 2; ++i) {
                const cv::Mat1f stacked = stack_luma(tessera::evcs::stacked(set.sheets[0], set.sheets[i + 1]));
                const double own = correlation(stacked, upscale_cover(luma_of(in.secrets[i])));
                CHECK(own > 0.25);  // halftoned text at 72x64 is noisy; the margins below are the point
                CHECK(own > correlation(stacked, upscale_cover(luma_of(in.secrets[1 - i]))) + 0.2);
                CHECK(own > std::abs(correlation(stacked, upscale_cover(luma_of(in.common)))) + 0.2);
                for (const cv::Mat& cover : in.covers)
                    CHECK(own > std::abs(correlation(stacked, upscale_cover(luma_of(cover)))) + 0.2);
                CHECK(set.report.stack_secret_correlation[i] == Approx(own).margin(0.05));
            }
            if (optimise) {
                for (std::size_t k = 0; k < 3; ++k)
                    CHECK(set.report.optimised[k].mssim > set.report.unoptimised[k].mssim);
                CHECK(set.report.leakage_optimised < 0.02);
            }
        }
}

TEST_CASE("the same inputs and seed give the same sheets") {
    const MagicSheetInputs in = test::small_set(SheetMode::color, {32, 24});
    const MagicSheetSet a = make_magic_sheets(in, true, OptimiseOptions{}, tessera::Rng(2));
    const MagicSheetSet b = make_magic_sheets(in, true, OptimiseOptions{}, tessera::Rng(2));
    for (std::size_t k = 0; k < a.sheets.size(); ++k)
        for (std::size_t c = 0; c < 3; ++c) CHECK(cv::countNonZero(a.sheets[k][c] != b.sheets[k][c]) == 0);
}

TEST_CASE("images of different sizes are refused, not resized") {
    MagicSheetInputs in = test::small_set(SheetMode::gray, {32, 24});
    in.secrets[1] = test::small_image("horse.png", SheetMode::gray, {32, 25});
    CHECK_THROWS_AS(make_magic_sheets(in, false, OptimiseOptions{}, tessera::Rng(1)), std::invalid_argument);
}

TEST_CASE("the leakage guard holds a set to its bound even when the energy invites leaking") {
    const MagicSheetInputs in = test::small_set(SheetMode::binary, {64, 64});
    OptimiseOptions opt;
    opt.leakage_weight = 0;  // nothing against leaking
    opt.coherence_weight = 0.5;
    const MagicSheetSet set = make_magic_sheets(in, true, opt, tessera::Rng(4));
    INFO("retries " << set.report.leakage_retries << ", fell back " << set.report.leakage_fallback);
    CHECK(set.report.leakage_retries > 0);  // the first attempt leaked
    CHECK(!set.report.leakage_fallback);
    CHECK(set.report.leakage_optimised <= opt.max_leakage);
    for (std::size_t k = 0; k < 3; ++k) CHECK(set.report.optimised[k].mssim > set.report.unoptimised[k].mssim);
}
