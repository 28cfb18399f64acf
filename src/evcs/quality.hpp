// The thesis's share-quality protocol (§5.4.2, Tables 5.2 / 5.3): blur the binary sheet with
// a 5x5 Gaussian (OpenCV's sigma for that size, 1.1), scale the cover up to the sheet's size
// (bilinear) and compare with MSSIM and PSNR.
#pragma once
#include <opencv2/core.hpp>

namespace tessera::evcs {

struct Quality {
    double mssim = 0;
    double psnr_db = 0;
};

// Subpixels (CV_8U, 1 = white) as tones in [0, 1].
cv::Mat1f sheet_tone(const cv::Mat1b& subpixels);
// The 5x5 Gaussian of the protocol.
cv::Mat1f blur_sheet(const cv::Mat1f& tone);
// The cover at the sheet's size (twice the input in each direction).
cv::Mat1f upscale_cover(const cv::Mat1f& cover);
// sheet: tones at output size; cover: tones at input size; both in [0, 1].
Quality sheet_quality(const cv::Mat1f& sheet, const cv::Mat1f& cover);

}  // namespace tessera::evcs
