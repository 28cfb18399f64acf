#include "job/image_input.hpp"

#include "core/png.hpp"

namespace tessera::job {

cv::Mat read_input_image(const std::filesystem::path& file, const SourcePos& pos) {
    const Image rgba = read_png(file, pos);
    bool opaque = true, grey = true;
    for (std::size_t i = 0; i < rgba.pixels.size(); i += 4) {
        const std::uint8_t* p = &rgba.pixels[i];
        opaque = opaque && p[3] == 255;
        grey = grey && p[0] == p[1] && p[1] == p[2];
    }
    const int channels = !opaque ? 4 : grey ? 1 : 3;
    cv::Mat out(rgba.height, rgba.width, CV_8UC(channels));
    for (int y = 0; y < rgba.height; ++y) {
        std::uint8_t* o = out.ptr<std::uint8_t>(y);
        for (int x = 0; x < rgba.width; ++x, o += channels)
            for (int c = 0; c < channels; ++c) o[c] = rgba.at(x, y)[c];
    }
    return out;
}

}  // namespace tessera::job
