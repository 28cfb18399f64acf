#include "evcs/quality.hpp"

#include <opencv2/imgproc.hpp>

#include "evcs/ssim.hpp"

namespace tessera::evcs {

cv::Mat1f sheet_tone(const cv::Mat1b& subpixels) {
    cv::Mat1f t;
    subpixels.convertTo(t, CV_32F);
    return t;
}

cv::Mat1f blur_sheet(const cv::Mat1f& tone) {
    cv::Mat1f out;
    cv::GaussianBlur(tone, out, {5, 5}, 0);
    return out;
}

cv::Mat1f upscale_cover(const cv::Mat1f& cover) {
    cv::Mat1f out;
    cv::resize(cover, out, {cover.cols * 2, cover.rows * 2}, 0, 0, cv::INTER_LINEAR);
    return out;
}

Quality sheet_quality(const cv::Mat1f& sheet, const cv::Mat1f& cover) {
    const cv::Mat1f blurred = blur_sheet(sheet), target = upscale_cover(cover);
    return {mssim(blurred, target, 1.0), psnr(blurred, target, 1.0)};
}

}  // namespace tessera::evcs
