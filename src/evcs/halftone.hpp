// Halftoning of grey levels to white/black dots for the EVCS inputs.
#pragma once
#include <opencv2/core.hpp>

#include "core/rng.hpp"

namespace tessera::evcs {

// Ostromoukhov's variable-coefficient error diffusion (SIGGRAPH 2001) with serpentine scan.
// grey: CV_32F in [0, 1], 1 = white. Returns CV_8U with 1 = white, 0 = black.
// As in the paper, the coefficients are chosen by the pixel's input level (not by the level
// after error has been added); error that would fall outside the image is dropped.
cv::Mat1b halftone_ostromoukhov(const cv::Mat1f& grey);

// Zhou and Fang's threshold-modulated variant (SIGGRAPH 2003): re-optimised weights and a
// threshold raised at random by a level-dependent amount, which breaks up the regular
// patterns Ostromoukhov's method leaves in the mid-tones. Same conventions.
cv::Mat1b halftone_zhou_fang(const cv::Mat1f& grey, Rng& rng);

struct ZhouFangLevel {
    double right, down_behind, down;  // normalised weights
    double strength;                  // threshold modulation, 0..1
};
// The interpolated table entry for an input level 0..255.
ZhouFangLevel zhou_fang_level(int level);

}  // namespace tessera::evcs
