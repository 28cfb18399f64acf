// How a stack survives hand stacking: the picture sheet shifted against the key (common) sheet
// by whole printer dots, simulated on the printed bitmaps (each subpixel is k x k dots).
//
// Measure: the Pearson correlation, over every printer dot of the image, of the light the
// stack passes (in luma for colour sets; outside its image a sheet is clear film) with the
// secret's tone scaled up bilinearly. No blur and no cells: it is what a check that rasterises
// both sheets, moves one and correlates the stack with the secret finds, and it does not
// depend on where a grid of cells falls (a coarser cell grid aligned with the blocks would
// split light gathered at block corners, a structure the tolerant arrangement relies on).
//
// A dot shift d = q k + r falls between whole-subpixel offsets q and q + 1: per axis the first
// k - r dots of each key subpixel see the picture at offset q, the last r at q + 1. So every
// dot of the stack is the light of one of four whole-subpixel offsets, over area fractions
// (k - r) / k and r / k per axis, and the mean light, the mean square light and the light's
// product with the secret are those fractions' weighted sums of per-offset sums, tabulated
// once per stack at subpixel resolution (the secret taken constant over a subpixel): every
// shift, at every k, costs a few flops. The figures depend on the shift in subpixels only.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

#include "core/image.hpp"


namespace tessera::evcs {

// A sheet's planes as in magic_sheet.hpp: CV_8U subpixels, 1 = clear.
using SheetPlanes = std::vector<cv::Mat1b>;

struct ShiftFigure {
    int dx_dots = 0, dy_dots = 0;  // picture sheet moved right / down against the key
    double correlation = 0;
};

struct AlignmentFigures {
    int dots_per_subpixel = 1;
    double aligned = 0;               // correlation at no shift
    std::vector<ShiftFigure> shifts;  // d = 1 .. 2k dots in x, y and both (8 directions)
    // The largest d (dots) such that every shift of at most d dots in each of the 8 directions
    // keeps at least half the aligned correlation (0 when one dot already loses it).
    int tolerance_dots = 0;
};

class StackAlignment {
public:
    // key, picture: the two sheets (same planes and size); secret: its tone at input size
    // (luma for colour sets), CV_32F; the sheets are twice its size.
    StackAlignment(const SheetPlanes& key, const SheetPlanes& picture, const cv::Mat1f& secret);
    // Correlation of the stack with the picture shifted by (dx, dy) dots, |dx|, |dy| <= 2k.
    double correlation(int dx_dots, int dy_dots, int dots_per_subpixel) const;
    AlignmentFigures figures(int dots_per_subpixel) const;
    // tolerance_dots of figures(k), without listing the shifts.
    int tolerance_dots(int dots_per_subpixel) const;

private:
    static constexpr int kLo = -2, kHi = 3;  // whole-subpixel offsets a shift of <= 2k dots touches
    static constexpr int kSpan = kHi - kLo + 1;
    static int index(int u, int v) { return (v - kLo) * kSpan + (u - kLo); }
    // Per offset, over the subpixels of the image: mean light, mean squared light, mean light
    // times the secret.
    std::vector<double> mean_, square_, with_secret_;
    double mean_secret_ = 0, var_secret_ = 0;
};

// The 8 unit directions the figures walk: x, y and diagonals, both signs.
const std::vector<cv::Point>& shift_directions();

// A stack preview with the picture sheet shifted by (dx, dy) dots, one pixel per subpixel:
// each pixel is the share of its area that lets light through (RGB as preview_image).
Image shifted_stack_preview(const SheetPlanes& key, const SheetPlanes& picture, int dx_dots, int dy_dots,
                              int dots_per_subpixel);

}  // namespace tessera::evcs
