// Information leakage of a single sheet about the secrets (the artefact of thesis Fig. 5.7).
//
// A sheet's block colours follow its own cover only; what can leak is the arrangement of the
// subpixels inside the blocks. Encoding picks arrangements uniformly (evcs.hpp), so they are
// independent of every secret; the optimiser prefers some arrangements, and the stacking
// constraints make those preferences depend on the secret. The leakage of sheet k about
// secret j is the conditional mutual information I(arrangement_k ; secret_j | cover_k) in
// bits per block, estimated from the block counts with the Miller-Madow correction (so a
// uniform encoding measures about 0). 1 bit would give the secret away block by block.
#pragma once
#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "evcs/evcs.hpp"

namespace tessera::evcs {

// Block counts n[cover bit][secret bit][pattern].
using PatternCounts = std::array<std::array<std::array<double, 16>, 2>, 2>;

PatternCounts count_patterns(const cv::Mat1b& patterns, const cv::Mat1b& cover, const cv::Mat1b& secret);
// I(pattern ; secret | cover) in bits per block, bias-corrected, clamped at 0.
double conditional_information(const PatternCounts& n);
// x log2 x for x = 0 .. n, to evaluate information_change on counts up to n - 1 quickly.
std::vector<double> xlog2x_table(int n);
// The exact change of blocks * I (uncorrected, in bits) when one block of cover c and secret s
// changes from pattern p0 to p != p0: information_added(p) + information_removed(p0), the
// parts of adding a block with p and of removing one with p0 (they touch different counts).
// xlog2x from xlog2x_table, covering every count in n plus one.
double information_added(const PatternCounts& n, bool c, bool s, int p, const std::vector<double>& xlog2x);
double information_removed(const PatternCounts& n, bool c, bool s, int p0, const std::vector<double>& xlog2x);
// The largest leakage of any sheet (common or share) about any secret, in bits per block.
double leakage_bits(const BinaryInputs& in, const BlockShares& shares);

}  // namespace tessera::evcs
