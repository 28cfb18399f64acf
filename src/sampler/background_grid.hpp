// thesis §3.2.1 and §3.3.4 (Fig. 3.4): the background grid that limits conflict checks
// to samples near a trial. Differs from the thesis: cells hold linked lists of sample
// indices (head per cell, next per sample) instead of one sample each, so the cell size
// is a speed knob rather than a correctness condition, and the toroidal wrap (§3.2.2) is
// done per cell: each visited cell carries the shift of the periodic image it stands for.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tessera::sampler {

class BackgroundGrid {
public:
    // Cells of at most cell_size on a side, tiling width x height exactly.
    BackgroundGrid(double width, double height, double cell_size, bool toroidal)
        : w_(width), h_(height), toroidal_(toroidal) {
        nx_ = std::max(1, static_cast<int>(std::ceil(width / cell_size)));
        ny_ = std::max(1, static_cast<int>(std::ceil(height / cell_size)));
        cw_ = width / nx_;
        ch_ = height / ny_;
        head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
    }

    void insert(double x, double y, std::int32_t index) {
        const std::size_t cell = static_cast<std::size_t>(clamp_y(cell_y(y))) * nx_ + clamp_x(cell_x(x));
        if (next_.size() <= static_cast<std::size_t>(index)) next_.resize(index + 1, -1);
        next_[index] = head_[cell];
        head_[cell] = index;
    }

    // Calls f(index, shift_x, shift_y) for every sample in the cells under the box
    // [x0, x1] x [y0, y1]; the shift moves the sample to the image inside the box.
    // f returns true to stop early; visit returns whether it was stopped.
    template <class F>
    bool visit(double x0, double y0, double x1, double y1, F&& f) const {
        int ix0 = cell_x(x0), ix1 = cell_x(x1), iy0 = cell_y(y0), iy1 = cell_y(y1);
        if (!toroidal_) {
            ix0 = clamp_x(ix0), ix1 = clamp_x(ix1), iy0 = clamp_y(iy0), iy1 = clamp_y(iy1);
        }
        for (int iy = iy0; iy <= iy1; ++iy) {
            const int wy = wrap(iy, ny_);
            const double sy = toroidal_ ? static_cast<double>((iy - wy) / ny_) * h_ : 0.0;
            const std::int32_t* row = head_.data() + static_cast<std::size_t>(wy) * nx_;
            for (int ix = ix0; ix <= ix1; ++ix) {
                const int wx = wrap(ix, nx_);
                const double sx = toroidal_ ? static_cast<double>((ix - wx) / nx_) * w_ : 0.0;
                for (std::int32_t i = row[wx]; i >= 0; i = next_[i])
                    if (f(i, sx, sy)) return true;
            }
        }
        return false;
    }

private:
    int cell_x(double x) const { return static_cast<int>(std::floor(x / cw_)); }
    int cell_y(double y) const { return static_cast<int>(std::floor(y / ch_)); }
    int clamp_x(int i) const { return std::clamp(i, 0, nx_ - 1); }
    int clamp_y(int i) const { return std::clamp(i, 0, ny_ - 1); }
    static int wrap(int i, int n) {
        const int m = i % n;
        return m < 0 ? m + n : m;
    }

    double w_, h_, cw_ = 0, ch_ = 0;
    bool toroidal_;
    int nx_ = 1, ny_ = 1;
    std::vector<std::int32_t> head_;
    std::vector<std::int32_t> next_;
};

}  // namespace tessera::sampler
