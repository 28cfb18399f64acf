// Input images of a job (PNG, read by core/png: a bad file gives one clear error and nothing
// on stderr).
#pragma once
#include <filesystem>
#include <opencv2/core.hpp>

#include "core/error.hpp"

namespace tessera::job {

// Any PNG (grey, RGB, palette, 8 or 16 bit, with or without alpha), as 8-bit sRGB with the
// fewest channels that hold it exactly: CV_8UC1 grey when R = G = B and opaque everywhere, else
// CV_8UC3 RGB when opaque, else CV_8UC4 RGBA (straight alpha). evcs::input_plane() reads it
// (alpha composited on white). Throws tessera::Error at pos, naming the file, when it cannot be
// read.
cv::Mat read_input_image(const std::filesystem::path& file, const SourcePos& pos);

}  // namespace tessera::job
