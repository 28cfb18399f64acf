// A Magic Sheet set (thesis ch. 5): one common sheet and N share sheets; stacking the common
// sheet on share i shows secret i. Binary, grey (halftoned) and colour inputs (C, M, Y planes
// halftoned and encoded separately, §5.3.4), optional optimisation, and the quality figures
// of thesis Tables 5.2 / 5.3.
#pragma once
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "core/names.hpp"
#include "core/rng.hpp"
#include "evcs/alignment.hpp"
#include "evcs/arrangement.hpp"
#include "evcs/optimise.hpp"

namespace tessera::evcs {

enum class SheetMode { binary, gray, color };
inline constexpr Name<SheetMode> kSheetModeNames[] = {
    {SheetMode::binary, "binary"}, {SheetMode::gray, "gray"}, {SheetMode::color, "color"}};
// Ostromoukhov (the thesis) or Zhou-Fang threshold modulation (halftone.hpp); binary inputs
// are thresholded instead.
enum class Halftone { ostromoukhov, zhou_fang };
inline constexpr Name<Halftone> kHalftoneNames[] = {{Halftone::ostromoukhov, "ostromoukhov"},
                                                    {Halftone::zhou_fang, "zhou-fang"}};

// Images of one size, 8 bits a channel: grey (CV_8UC1), RGB (CV_8UC3) or RGBA (CV_8UC4, straight
// alpha), each with its own number of channels. They are read a plane at a time (input_plane()):
// all of them as floats would be 4 bytes a pixel and plane (240 MiB for a 2048 x 2048 colour set).
struct MagicSheetInputs {
    SheetMode mode = SheetMode::gray;
    Halftone halftone = Halftone::ostromoukhov;
    Arrangement arrangement = Arrangement::plain;
    cv::Mat common;
    std::vector<cv::Mat> covers;
    std::vector<cv::Mat> secrets;
};

// A plane of an input image as tones in [0, 1]: R, G or B (channel 0, 1, 2) composited over
// white, or kLuma, their luma (OpenCV's RGB -> grey weights), which binary and grey sets use.
inline constexpr int kLuma = -1;
cv::Mat1f input_plane(const cv::Mat& image, int channel);

struct SheetFigures {
    double mssim = 0, psnr_db = 0;
};

struct MagicSheetReport {
    std::vector<SheetFigures> unoptimised;  // per sheet, common first
    std::vector<SheetFigures> optimised;    // empty when not optimised
    double leakage_unoptimised = 0;         // bits per block, leakage.hpp
    double leakage_optimised = 0;
    // The guard on options.max_leakage: a channel that leaks more is optimised again with a
    // leakage weight of 1, then 10, and left unoptimised if it still does.
    int leakage_retries = 0;
    bool leakage_fallback = false;
    std::vector<double> stack_secret_correlation;  // per stack: blurred stack vs its secret
    double encode_seconds = 0, optimise_seconds = 0;
};

// A sheet (SheetPlanes, alignment.hpp) is one plane (K: binary, gray) or three (C, M, Y:
// color) of 2W x 2H subpixels, CV_8U with 1 = white (no ink), 0 = ink.

struct MagicSheetSet {
    std::vector<SheetPlanes> sheets;  // common first, then share 1..N
    std::vector<StackAlignment> alignment;  // per stack: its correlation under shifts
    MagicSheetReport report;
};

// Throws std::invalid_argument on images of different sizes or counts, or when asked to
// optimise an arrangement that cannot be (arrangement.hpp).
MagicSheetSet make_magic_sheets(const MagicSheetInputs& in, bool optimise, const OptimiseOptions& options,
                                const Rng& rng);

// The stack of two sheets (stack i of a set: the common sheet on share i + 1), made on demand:
// a set keeps no stacks, each would be another sheet in memory.
SheetPlanes stacked(const SheetPlanes& key, const SheetPlanes& picture);

// A sheet, or with `over` the stack of `over` laid on it (made as it goes: no stack is kept), as
// palette indices, one pixel per subpixel: bit c is set where plane c lets light through.
// Written as an indexed PNG (PngOptions::palette) it is a third (colour) to a 24th (grey) of
// the RGB data to compress, most of a large set's run time otherwise.
Image preview_indices(const SheetPlanes& sheet, const SheetPlanes* over = nullptr);
// The sRGB colour of each index: ink is black (K), or the cyan, magenta, yellow primaries.
std::vector<std::array<std::uint8_t, 3>> preview_palette(std::size_t planes);
// A sheet as an 8-bit sRGB preview image (RGB): preview_indices through preview_palette.
Image preview_image(const SheetPlanes& sheet);

}  // namespace tessera::evcs
