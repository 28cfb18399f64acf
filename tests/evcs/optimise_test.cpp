#include "evcs/optimise.hpp"

#include <catch2/catch.hpp>
#include <utility>

#include "evcs/halftone.hpp"
#include "evcs/leakage.hpp"
#include "evcs/quality.hpp"
#include "test_images.hpp"

using namespace tessera::evcs;

namespace {

struct GreySet {
    BinaryInputs bits;
    std::vector<cv::Mat1f> covers;  // common first
};

GreySet grey_set(cv::Size size) {
    const MagicSheetInputs in = test::small_set(SheetMode::gray, size);
    GreySet g;
    g.covers = {input_plane(in.common, kLuma), input_plane(in.covers[0], kLuma), input_plane(in.covers[1], kLuma)};
    g.bits.common = halftone_ostromoukhov(g.covers[0]);
    for (std::size_t i = 1; i < 3; ++i) g.bits.covers.push_back(halftone_ostromoukhov(g.covers[i]));
    for (const cv::Mat& s : in.secrets) g.bits.secrets.push_back(halftone_ostromoukhov(input_plane(s, kLuma)));
    return g;
}

// cv::Mat copies share pixels; the tests need independent copies.
BlockShares deep_copy(const BlockShares& b) {
    BlockShares c{b.common.clone(), {}};
    for (const cv::Mat1b& s : b.shares) c.shares.push_back(s.clone());
    return c;
}

// One encoding (Rng(seed)) optimised twice, with options a and b (both from Rng(seed + 1)).
std::pair<BlockShares, BlockShares> optimised_twice(const GreySet& g, std::uint64_t seed, const OptimiseOptions& a,
                                                    const OptimiseOptions& b) {
    tessera::Rng rng(seed);
    const BlockShares start = encode_evcs(g.bits, rng);
    std::pair<BlockShares, BlockShares> out{deep_copy(start), deep_copy(start)};
    optimise_shares(g.bits, g.covers, out.first, a, tessera::Rng(seed + 1));
    optimise_shares(g.bits, g.covers, out.second, b, tessera::Rng(seed + 1));
    return out;
}

double sheet_mssim(const cv::Mat1b& patterns, const cv::Mat1f& cover) {
    return sheet_quality(sheet_tone(expand_blocks(patterns)), cover).mssim;
}

}  // namespace

TEST_CASE("optimised shares still obey the table, look more like their covers, and do not leak") {
    const GreySet g = grey_set({96, 80});
    tessera::Rng rng(3);
    BlockShares shares = encode_evcs(g.bits, rng);
    const BlockShares before = deep_copy(shares);
    optimise_shares(g.bits, g.covers, shares, OptimiseOptions{}, tessera::Rng(4));
    CHECK(obeys_lut(g.bits, shares));
    // Thesis Table 5.2: grey sets gain at most 0.05 MSSIM; require at least that on every sheet.
    CHECK(sheet_mssim(shares.common, g.covers[0]) > sheet_mssim(before.common, g.covers[0]) + 0.05);
    for (int i = 0; i < 2; ++i)
        CHECK(sheet_mssim(shares.shares[i], g.covers[i + 1]) > sheet_mssim(before.shares[i], g.covers[i + 1]) + 0.05);
    CHECK(leakage_bits(g.bits, shares) < 0.01);
}

TEST_CASE("the leakage term keeps annealing with coherence from revealing the secrets") {
    const GreySet g = grey_set({64, 64});
    OptimiseOptions opt;
    opt.sweeps = 4;
    opt.start_temperature = 0.05;
    opt.coherence_weight = 0.05;
    OptimiseOptions no_guard = opt;
    no_guard.leakage_weight = 0;
    const auto [guarded, unguarded] = optimised_twice(g, 5, opt, no_guard);
    CHECK(leakage_bits(g.bits, guarded) < 0.01);
    CHECK(leakage_bits(g.bits, unguarded) > leakage_bits(g.bits, guarded));
}

TEST_CASE("optimisation does not depend on the thread count") {
    const GreySet g = grey_set({40, 72});
    OptimiseOptions opt;
    opt.start_temperature = 0.02;
    opt.threads = 1;
    OptimiseOptions two_threads = opt;
    two_threads.threads = 2;
    const auto [one, two] = optimised_twice(g, 8, opt, two_threads);
    CHECK(cv::countNonZero(one.common != two.common) == 0);
    CHECK(cv::countNonZero(one.shares[1] != two.shares[1]) == 0);
}

TEST_CASE("the last sweeps, on the report's MSSIM itself, raise every sheet's MSSIM above the squared error's") {
    const GreySet g = grey_set({96, 80});
    OptimiseOptions sse_only;
    sse_only.ssim_sweeps = 0;
    const auto [sse, measured] = optimised_twice(g, 13, sse_only, OptimiseOptions{});
    CHECK(obeys_lut(g.bits, measured));
    CHECK(leakage_bits(g.bits, measured) < 0.01);
    CHECK(sheet_mssim(measured.common, g.covers[0]) > sheet_mssim(sse.common, g.covers[0]) + 0.03);
    for (int i = 0; i < 2; ++i)
        CHECK(sheet_mssim(measured.shares[i], g.covers[i + 1]) > sheet_mssim(sse.shares[i], g.covers[i + 1]) + 0.03);
}
