#include "evcs/alignment.hpp"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "test_images.hpp"

using namespace tessera::evcs;

namespace {

// Brute force at printer dots: every subpixel k x k dots, the picture moved by (dx, dy) dots
// with clear film around it, the light of every dot correlated with the secret scaled to the
// subpixels (bilinear) and held over each subpixel's dots.
double dot_correlation(const SheetPlanes& key, const SheetPlanes& picture, const cv::Mat1f& secret, int dx, int dy,
                       int k) {
    const double w3[] = {0.299, 0.587, 0.114};
    cv::Mat1f light;
    for (std::size_t c = 0; c < key.size(); ++c) {
        cv::Mat1b kd, pd;
        cv::resize(key[c], kd, {}, k, k, cv::INTER_NEAREST);
        cv::resize(picture[c], pd, {}, k, k, cv::INTER_NEAREST);
        cv::Mat1b moved(pd.size(), std::uint8_t(1));
        for (int y = 0; y < pd.rows; ++y)
            for (int x = 0; x < pd.cols; ++x) {
                const int sx = x - dx, sy = y - dy;
                if (sx >= 0 && sy >= 0 && sx < pd.cols && sy < pd.rows) moved(y, x) = pd(sy, sx);
            }
        cv::Mat1f plane;
        cv::Mat1b(kd & moved).convertTo(plane, CV_32F, key.size() == 1 ? 1.0 : w3[c]);
        light = c == 0 ? plane : cv::Mat1f(light + plane);
    }
    cv::Mat1f tone, dots;
    cv::resize(secret, tone, key[0].size(), 0, 0, cv::INTER_LINEAR);
    cv::resize(tone, dots, light.size(), 0, 0, cv::INTER_NEAREST);
    cv::Scalar ma, sa, mb, sb;
    cv::meanStdDev(light, ma, sa);
    cv::meanStdDev(dots, mb, sb);
    return cv::Mat1f(light - ma[0]).dot(cv::Mat1f(dots - mb[0])) / (light.total() * sa[0] * sb[0]);
}

cv::Mat1f secret_luma(const cv::Mat& secret) { return input_plane(secret, kLuma); }

}  // namespace

TEST_CASE("shifted stacks: the tabulated correlation is the brute-force one at printer dots", "[evcs][alignment]") {
    // 150 rows (300 subpixel rows): the tables are summed in bands of 64 subpixel rows.
    for (const auto& [mode, size] : {std::pair{SheetMode::gray, cv::Size(40, 32)}, std::pair{SheetMode::color, cv::Size(40, 32)},
                                     std::pair{SheetMode::color, cv::Size(24, 150)}}) {
        INFO(name_of(kSheetModeNames, mode) << " " << size);
        const MagicSheetInputs in = test::small_set(mode, size);
        const MagicSheetSet set = make_magic_sheets(in, false, {}, tessera::Rng(3));
        const cv::Mat1f secret = secret_luma(in.secrets[0]);
        const StackAlignment& a = set.alignment.at(0);
        for (int k : {1, 3})
            for (cv::Point d : {cv::Point(0, 0), cv::Point(1, 0), cv::Point(-2, 1), cv::Point(2 * k, -2 * k),
                                cv::Point(k + 1, k - 1)}) {
                INFO("k " << k << " shift " << d);
                CHECK(a.correlation(d.x, d.y, k) == Approx(dot_correlation(set.sheets[0], set.sheets[1], secret, d.x,
                                                                           d.y, k))
                                                        .margin(1e-5));
            }
        // The figures depend on the shift in subpixels only.
        CHECK(a.correlation(3, 2, 4) == Approx(a.correlation(6, 4, 8)).margin(1e-9));
    }
}

TEST_CASE("the tolerance is the last shift that keeps half the aligned correlation", "[evcs][alignment]") {
    const MagicSheetInputs in = test::small_set(SheetMode::gray, {48, 48});
    const MagicSheetSet set = make_magic_sheets(in, true, {}, tessera::Rng(5));
    const StackAlignment& a = set.alignment.at(1);
    for (int k : {2, 6, 12}) {
        INFO("k " << k);
        const AlignmentFigures f = a.figures(k);
        CHECK(f.shifts.size() == static_cast<std::size_t>(16 * k));
        CHECK(f.tolerance_dots == a.tolerance_dots(k));
        REQUIRE(f.tolerance_dots < 2 * k);
        bool next_fails = false;
        for (const ShiftFigure& s : f.shifts) {
            const int d = std::max(std::abs(s.dx_dots), std::abs(s.dy_dots));
            if (d <= f.tolerance_dots) CHECK(s.correlation >= f.aligned / 2);
            if (d == f.tolerance_dots + 1 && s.correlation < f.aligned / 2) next_fails = true;
        }
        CHECK(next_fails);
    }
    // The plain arrangement loses half its contrast within half a subpixel.
    CHECK(a.tolerance_dots(12) <= 6);
}

TEST_CASE("a shifted stack preview unshifted is the stack preview", "[evcs][alignment]") {
    const MagicSheetInputs in = test::small_set(SheetMode::color, {20, 16});
    const MagicSheetSet set = make_magic_sheets(in, false, {}, tessera::Rng(2));
    CHECK(shifted_stack_preview(set.sheets[0], set.sheets[2], 0, 0, 3).pixels == preview_image(stacked(set.sheets[0], set.sheets[2])).pixels);
    // The indexed stack preview (made without a stack) is the stack's colours.
    const tessera::Image indices = preview_indices(set.sheets[0], &set.sheets[2]);
    const auto palette = preview_palette(3);
    const tessera::Image rgb = preview_image(stacked(set.sheets[0], set.sheets[2]));
    for (std::size_t i = 0; i < indices.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) CHECK(palette[indices.pixels[i]][c] == rgb.pixels[3 * i + c]);
    // Moved by a whole subpixel, it is the AND with the picture one subpixel over.
    SheetPlanes expected;
    for (std::size_t c = 0; c < 3; ++c) {
        cv::Mat1b pic(set.sheets[2][c].size(), std::uint8_t(1));
        set.sheets[2][c](cv::Rect(0, 0, pic.cols - 1, pic.rows)).copyTo(pic(cv::Rect(1, 0, pic.cols - 1, pic.rows)));
        expected.push_back(set.sheets[0][c] & pic);
    }
    CHECK(shifted_stack_preview(set.sheets[0], set.sheets[2], 3, 0, 3).pixels == preview_image(expected).pixels);
    // Half a subpixel over, every pixel is 0, half or all light.
    for (std::uint8_t v : shifted_stack_preview(set.sheets[0], set.sheets[2], 0, -1, 2).pixels)
        CHECK((v == 0 || v == 128 || v == 255));
}
