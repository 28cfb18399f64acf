// Mean structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004) and PSNR, as
// scikit-image computes them with gaussian_weights=True: Gaussian window sigma 1.5 truncated
// at 3.5 sigma (11x11), K1 = 0.01, K2 = 0.03, population covariance, mean of the SSIM map
// over the image less a 5-pixel border.
#pragma once
#include <opencv2/core.hpp>

namespace tessera::evcs {

constexpr int kSsimRadius = 5;
constexpr double kSsimSigma = 1.5;

// The normalised 11-tap window (a column vector, CV_64F).
cv::Mat ssim_window();

// a and b: single-channel images of one size, any depth; data_range = L (255 for 8-bit).
double mssim(const cv::Mat& a, const cv::Mat& b, double data_range);
double psnr(const cv::Mat& a, const cv::Mat& b, double data_range);

}  // namespace tessera::evcs
