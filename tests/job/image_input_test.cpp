#include "job/image_input.hpp"

#include <catch2/catch.hpp>

#include "core/png.hpp"
#include "evcs/magic_sheet.hpp"
#include "support.hpp"

using tessera::evcs::input_plane;
using tessera::evcs::kLuma;

namespace {

// The input tones as they were made before inputs were kept in 8 bits (all planes as floats at
// once): a Magic Sheet set's bytes depend on them being exactly these.
float reference(const std::uint8_t* p, int channel) {
    const float a = p[3] / 255.f;
    float rgb[3];
    for (int c = 0; c < 3; ++c) rgb[c] = (p[c] / 255.f) * a + (1 - a);
    return channel == kLuma ? 0.299f * rgb[0] + 0.587f * rgb[1] + 0.114f * rgb[2] : rgb[channel];
}

tessera::Image pattern(bool grey, bool opaque) {
    tessera::Image im(37, 23, 4);
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            std::uint8_t* p = im.at(x, y);
            p[0] = static_cast<std::uint8_t>(7 * x + 11 * y);
            p[1] = grey ? p[0] : static_cast<std::uint8_t>(3 * x * y + 5);
            p[2] = grey ? p[0] : static_cast<std::uint8_t>(255 - 6 * x);
            p[3] = opaque ? 255 : static_cast<std::uint8_t>(x * 7);
        }
    return im;
}

}  // namespace

TEST_CASE("input images keep the fewest 8-bit channels, and their planes are the float tones exactly", "[job][magic_sheet]") {
    test::TempDir dir;
    struct Case {
        bool grey, opaque;
        int channels;
    };
    for (const Case c : {Case{true, true, 1}, Case{false, true, 3}, Case{true, false, 4}, Case{false, false, 4}}) {
        INFO("grey " << c.grey << " opaque " << c.opaque);
        const auto file = dir.path / "in.png";
        tessera::write_png(file, pattern(c.grey, c.opaque));
        const cv::Mat image = tessera::job::read_input_image(file, {});
        CHECK(image.depth() == CV_8U);
        CHECK(image.channels() == c.channels);
        const tessera::Image rgba = tessera::read_png(file);
        int differ = 0;
        for (int channel : {0, 1, 2, kLuma}) {
            const cv::Mat1f plane = input_plane(image, channel);
            for (int y = 0; y < rgba.height; ++y)
                for (int x = 0; x < rgba.width; ++x) differ += plane(y, x) != reference(rgba.at(x, y), channel);
        }
        CHECK(differ == 0);
    }
}
