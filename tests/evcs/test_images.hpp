// Small versions of the shared test images (8-bit grey or RGB), so that the EVCS tests stay fast.
#pragma once
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "evcs/magic_sheet.hpp"
#include "support.hpp"

namespace test {

inline cv::Mat small_image(const std::string& name, tessera::evcs::SheetMode mode, cv::Size size) {
    const bool color = mode == tessera::evcs::SheetMode::color;
    cv::Mat m = cv::imread((shared_dir() / "images" / name).string(), color ? cv::IMREAD_COLOR : cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw std::runtime_error("cannot read " + name);
    if (color) cv::cvtColor(m, m, cv::COLOR_BGR2RGB);
    cv::resize(m, m, size, 0, 0, cv::INTER_AREA);
    return m;
}

inline tessera::evcs::MagicSheetInputs small_set(tessera::evcs::SheetMode mode, cv::Size size) {
    using tessera::evcs::SheetMode;
    tessera::evcs::MagicSheetInputs in;
    in.mode = mode;
    if (mode == SheetMode::binary) {
        in.common = small_image("text.png", mode, size);
        in.covers = {small_image("page.png", mode, size), small_image("horse.png", mode, size)};
        in.secrets = {small_image("camera.png", mode, size), small_image("astronaut.png", mode, size)};
    } else if (mode == SheetMode::gray) {
        in.common = small_image("camera.png", mode, size);
        in.covers = {small_image("moon.png", mode, size), small_image("astronaut.png", mode, size)};
        in.secrets = {small_image("text.png", mode, size), small_image("horse.png", mode, size)};
    } else {
        in.common = small_image("coffee.png", mode, size);
        in.covers = {small_image("chelsea.png", mode, size), small_image("astronaut.png", mode, size)};
        in.secrets = {small_image("horse.png", mode, size), small_image("text.png", mode, size)};
    }
    return in;
}

}  // namespace test
