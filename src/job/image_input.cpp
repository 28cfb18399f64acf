#include "job/image_input.hpp"

#include <png.h>

#include <vector>

namespace tessera::job {

namespace {
constexpr double kMaxPixels = 100e6;  // far beyond any sheet that fits a page
}

cv::Mat read_input_image(const std::filesystem::path& file, bool color, const SourcePos& pos) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    auto fail = [&](const std::string& why) -> cv::Mat {
        png_image_free(&image);
        throw Error("cannot read image " + file.string() + ": " + why, pos);
    };
    if (!png_image_begin_read_from_file(&image, file.string().c_str()))
        return fail(std::string("not a readable PNG (") + image.message + ")");
    if (static_cast<double>(image.width) * image.height > kMaxPixels) return fail("more than 100 megapixels");
    image.format = PNG_FORMAT_RGBA;
    std::vector<png_byte> rgba(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr))
        return fail(std::string("not a readable PNG (") + image.message + ")");
    const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
    cv::Mat out(h, w, color ? CV_32FC3 : CV_32FC1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const png_byte* p = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
            const float a = p[3] / 255.f;
            float rgb[3];
            for (int c = 0; c < 3; ++c) rgb[c] = (p[c] / 255.f) * a + (1 - a);  // over white
            if (color)
                out.at<cv::Vec3f>(y, x) = {rgb[0], rgb[1], rgb[2]};
            else
                out.at<float>(y, x) = 0.299f * rgb[0] + 0.587f * rgb[1] + 0.114f * rgb[2];
        }
    return out;
}

}  // namespace tessera::job
