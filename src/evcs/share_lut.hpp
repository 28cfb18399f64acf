// Share look-up table for the 2x2-expansion EVCS with a common share (thesis §5.3.1, Fig. 5.2).
//
// A block is 2x2 subpixels, stored as a 4-bit pattern: bit (2*dy + dx) set = subpixel
// (dx, dy) white (clear on the transparency). Stacking two sheets is bitwise AND.
// Contrast rules (the thesis leaves them to its figure; these are the (2,2)-EVCS ones):
//   share block white = 2 white subpixels, share block black = 1,
//   stacked block white = exactly 1 white subpixel, stacked block black = 0,
// so every secret-white block of a stack is lighter than every secret-black block, whatever
// the covers, and a stack shows nothing of the covers. Every combination of cover and
// secret colours is realisable, for any number of shares around one common share: given the
// common block, each share block only has to satisfy its own stack.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace tessera::evcs {

using Pattern = std::uint8_t;

constexpr int white_count(Pattern p) { return (p & 1) + ((p >> 1) & 1) + ((p >> 2) & 1) + ((p >> 3) & 1); }
constexpr int share_whites(bool white) { return white ? 2 : 1; }
constexpr int stack_whites(bool white) { return white ? 1 : 0; }
constexpr Pattern stack(Pattern a, Pattern b) { return static_cast<Pattern>(a & b); }

// True when a share block and the common block encode their covers and the secret.
constexpr bool obeys_lut(Pattern share, Pattern common, bool share_white, bool common_white, bool secret_white) {
    return white_count(share) == share_whites(share_white) && white_count(common) == share_whites(common_white) &&
           white_count(stack(share, common)) == stack_whites(secret_white);
}

class ShareLut {
public:
    ShareLut();
    // Every block a sheet may carry for a white (or black) cover pixel.
    const std::vector<Pattern>& blocks(bool white) const { return blocks_[white]; }
    // Every share block valid beside the given common block.
    const std::vector<Pattern>& partners(Pattern common, bool share_white, bool secret_white) const {
        return partners_[common][share_white][secret_white];
    }

private:
    std::array<std::vector<Pattern>, 2> blocks_;
    std::array<std::array<std::array<std::vector<Pattern>, 2>, 2>, 16> partners_;
};

// The table, enumerated once (it never changes).
const ShareLut& share_lut();

}  // namespace tessera::evcs
