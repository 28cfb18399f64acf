// Halftoning of grey levels to white/black dots for the EVCS inputs.
#pragma once
#include <opencv2/core.hpp>

namespace tessera::evcs {

// Ostromoukhov's variable-coefficient error diffusion (SIGGRAPH 2001) with serpentine scan.
// grey: CV_32F in [0, 1], 1 = white. Returns CV_8U with 1 = white, 0 = black.
// As in the paper, the coefficients are chosen by the pixel's input level (not by the level
// after error has been added); error that would fall outside the image is dropped.
cv::Mat1b halftone_ostromoukhov(const cv::Mat1f& grey);

}  // namespace tessera::evcs
