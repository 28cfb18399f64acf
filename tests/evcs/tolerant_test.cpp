#include "evcs/tolerant.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "evcs/leakage.hpp"
#include "evcs/magic_sheet.hpp"
#include "evcs/quality.hpp"
#include "test_images.hpp"

using namespace tessera::evcs;

namespace {

cv::Mat1b random_bits(cv::Size size, std::uint64_t seed) {
    cv::Mat1b m(size);
    tessera::Rng rng(seed);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) m(y, x) = static_cast<std::uint8_t>(rng.below(2));
    return m;
}

// Random bits constant on 2x2 squares (a secret at super-block resolution).
cv::Mat1b coarse_bits(cv::Size size, std::uint64_t seed) {
    cv::Mat1b m;
    cv::resize(random_bits({(size.width + 1) / 2, (size.height + 1) / 2}, seed), m, {}, 2, 2, cv::INTER_NEAREST);
    return m(cv::Rect({0, 0}, size)).clone();
}

BinaryInputs random_inputs(cv::Size size, int shares, bool coarse_secrets) {
    BinaryInputs in;
    in.common = random_bits(size, 1);
    for (int i = 0; i < shares; ++i) {
        in.covers.push_back(random_bits(size, 10 + i));
        in.secrets.push_back(coarse_secrets ? coarse_bits(size, 20 + i) : random_bits(size, 20 + i));
    }
    return in;
}

// I(the patterns of a horizontal pair of blocks in one super-block ; their secret bits | the
// covers of both blocks on both sheets) in bits per pair, plug-in with the Miller-Madow correction: what
// a single sheet shows about a secret through the joint arrangement of neighbouring blocks
// (leakage.hpp counts single blocks only).
double pair_information(const cv::Mat1b& sheet, const cv::Mat1b& cover, const cv::Mat1b& common, const cv::Mat1b& secret) {
    std::map<int, double> n_csp, n_cs, n_cp, n_c;
    double total = 0;
    for (int y = 0; y < sheet.rows; ++y)
        for (int x = 0; x + 1 < sheet.cols; x += 2) {
            const int c = cover(y, x) + 2 * cover(y, x + 1) + 4 * common(y, x) + 8 * common(y, x + 1);
            const int s = secret(y, x) + 2 * secret(y, x + 1), p = sheet(y, x) + 16 * sheet(y, x + 1);
            n_csp[(c * 4 + s) * 256 + p] += 1;
            n_cs[c * 4 + s] += 1;
            n_cp[c * 256 + p] += 1;
            n_c[c] += 1;
            total += 1;
        }
    auto f = [](const std::map<int, double>& m) {
        double a = 0;
        for (const auto& [k, v] : m) a += v * std::log2(v);
        return a;
    };
    const double bins = static_cast<double>(n_csp.size()) - n_cs.size() - n_cp.size() + n_c.size();
    return std::max(0.0, (f(n_csp) - f(n_cs) - f(n_cp) + f(n_c)) / total - bins / (2 * total * std::log(2.0)));
}

}  // namespace

TEST_CASE("tolerant: every block of every sheet and stack obeys the table, for any inputs", "[evcs][tolerant]") {
    for (bool coarse : {true, false}) {
        const BinaryInputs in = random_inputs({37, 29}, 3, coarse);
        tessera::Rng rng(7);
        CHECK(obeys_lut(in, encode_tolerant(in, rng)));
    }
}

TEST_CASE("tolerant: single sheets say nothing of secrets constant on super-blocks", "[evcs][tolerant]") {
    const BinaryInputs in = random_inputs({256, 256}, 2, true);
    tessera::Rng rng(3);
    const BlockShares out = encode_tolerant(in, rng);
    CHECK(leakage_bits(in, out) < 0.005);
    for (std::size_t i = 0; i < 2; ++i) {
        INFO("share " << i + 1);
        CHECK(pair_information(out.shares[i], in.covers[i], in.common, in.secrets[i]) < 0.01);
        // The key knows no secret at all.
        CHECK(pair_information(out.common, in.common, in.covers[i], in.secrets[i]) < 0.01);
    }
    // A secret that changes inside super-blocks shows through the pairs (hence secret_cell = 2).
    const BinaryInputs fine = random_inputs({256, 256}, 1, false);
    tessera::Rng rng2(3);
    const BlockShares leaky = encode_tolerant(fine, rng2);
    CHECK(pair_information(leaky.shares[0], fine.covers[0], fine.common, fine.secrets[0]) > 0.1);
}

TEST_CASE("tolerant: encoding is reproducible from the seed and varies with it", "[evcs][tolerant]") {
    const BinaryInputs in = random_inputs({40, 30}, 2, true);
    tessera::Rng a(5), b(5), c(6);
    const BlockShares x = encode_tolerant(in, a), y = encode_tolerant(in, b), z = encode_tolerant(in, c);
    CHECK(cv::countNonZero(x.common != y.common) == 0);
    CHECK(cv::countNonZero(x.shares[1] != y.shares[1]) == 0);
    CHECK(cv::countNonZero(x.common != z.common) > 0);
}

TEST_CASE("tolerant: 1.5 times the alignment tolerance of the plain arrangement, still recognisable", "[evcs][tolerant]") {
    // The example job's images (88 x 88 grey; the secrets are words).
    auto image = [](const char* name) {
        cv::Mat f;
        cv::imread(std::string(TESSERA_SOURCE_DIR "/examples/images/") + name, cv::IMREAD_GRAYSCALE).convertTo(f, CV_32F, 1.0 / 255);
        return f;
    };
    MagicSheetInputs in;
    in.common = image("sun.png");
    in.covers = {image("waves.png"), image("tiles.png")};
    in.secrets = {image("secret-key.png"), image("secret-open.png")};
    const MagicSheetSet plain = make_magic_sheets(in, false, {}, tessera::Rng(2026));
    const MagicSheetSet optimised = make_magic_sheets(in, true, {}, tessera::Rng(2026));
    in.arrangement = Arrangement::tolerant;
    const MagicSheetSet tolerant = make_magic_sheets(in, false, {}, tessera::Rng(2026));
    CHECK_THROWS_AS(make_magic_sheets(in, true, {}, tessera::Rng(2026)), std::invalid_argument);
    // At 96 dots per subpixel the tolerance is nearly continuous (1/96 of a subpixel a step).
    const int k = 96;
    for (std::size_t i = 0; i < 2; ++i) {
        INFO("stack " << i + 1);
        const int p = plain.alignment[i].tolerance_dots(k), o = optimised.alignment[i].tolerance_dots(k),
                  t = tolerant.alignment[i].tolerance_dots(k);
        INFO("plain " << p << " dots (optimised " << o << "), tolerant " << t << " dots at " << k << " dots per subpixel");
        INFO("blurred stack correlation " << tolerant.report.stack_secret_correlation[i]);
        CHECK(2 * t >= 3 * p);
        CHECK(2 * t >= 3 * o);
        // Recognisable: the blurred stack shows its secret, and it alone.
        const double shown = tolerant.report.stack_secret_correlation[i];
        CHECK(shown >= 0.4);
        const cv::Mat1b stack = stacked(tolerant.sheets[0], tolerant.sheets[i + 1])[0];
        const SheetRows rows = [&](int y0, int y1) { return sheet_tone(stack.rowRange(y0, y1)); };
        for (const cv::Mat* other : {&in.common, &in.covers[0], &in.covers[1], &in.secrets[1 - i]})
            CHECK(shown >= blurred_correlation(rows, stack.cols, stack.rows, *other) + 0.2);
    }
}
