// thesis §3.2.1 and §3.3.4 (Fig. 3.4): the background grid that limits conflict checks
// to items near a trial. Differs from the thesis: a cell holds a linked list of items
// (normally at most one) stored inline in the grid, so the cell size is a speed knob
// rather than a correctness condition and a visit touches one cache line per item; the
// toroidal wrap (§3.2.2) is done per cell: each visited cell carries the shift of the
// periodic image it stands for.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tessera::sampler {

template <class Item>
class BackgroundGrid {
public:
    // Cells of at most cell_size on a side, tiling width x height exactly.
    BackgroundGrid(double width, double height, double cell_size, bool toroidal)
        : w_(width), h_(height), toroidal_(toroidal) {
        nx_ = std::max(1, static_cast<int>(std::ceil(width / cell_size)));
        ny_ = std::max(1, static_cast<int>(std::ceil(height / cell_size)));
        inv_cw_ = nx_ / width;
        inv_ch_ = ny_ / height;
        head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
    }

    void insert(double x, double y, const Item& item) {
        const std::size_t cell = static_cast<std::size_t>(clamp_y(cell_y(y))) * nx_ + clamp_x(cell_x(x));
        nodes_.push_back({item, head_[cell]});
        head_[cell] = static_cast<std::int32_t>(nodes_.size() - 1);
    }

    // Calls f(item, shift_x, shift_y) for every item in the cells under the box
    // [cx - hx, cx + hx] x [cy - hy, cy + hy]; the shift moves the item to its image
    // near (cx, cy). f returns true to stop early; visit returns whether it was stopped.
    template <class F>
    bool visit(double cx, double cy, double hx, double hy, F&& f) const {
        int ix0 = cell_x(cx - hx), ix1 = cell_x(cx + hx), iy0 = cell_y(cy - hy), iy1 = cell_y(cy + hy);
        if (!toroidal_) ix0 = clamp_x(ix0), ix1 = clamp_x(ix1), iy0 = clamp_y(iy0), iy1 = clamp_y(iy1);
        int wx0 = ix0, wy = iy0;
        double sx0 = 0, sy = 0;
        if (toroidal_) wrap(ix0, nx_, w_, wx0, sx0), wrap(iy0, ny_, h_, wy, sy);
        // Wrapped indices and image shifts advance incrementally: no division per cell.
        for (int iy = iy0; iy <= iy1; ++iy) {
            const std::int32_t* row = head_.data() + static_cast<std::size_t>(wy) * nx_;
            int wx = wx0;
            double sx = sx0;
            for (int ix = ix0; ix <= ix1; ++ix) {
                for (std::int32_t i = row[wx]; i >= 0; i = nodes_[i].next)
                    if (f(nodes_[i].item, sx, sy)) return true;
                if (++wx == nx_) wx = 0, sx += w_;
            }
            if (++wy == ny_) wy = 0, sy += h_;
        }
        return false;
    }

private:
    struct Node {
        Item item;
        std::int32_t next;
    };

    // floor without a library call: the cast truncates towards zero.
    static int floor_int(double v) {
        const int i = static_cast<int>(v);
        return i - (v < i);
    }
    int cell_x(double x) const { return floor_int(x * inv_cw_); }
    int cell_y(double y) const { return floor_int(y * inv_ch_); }
    int clamp_x(int i) const { return std::clamp(i, 0, nx_ - 1); }
    int clamp_y(int i) const { return std::clamp(i, 0, ny_ - 1); }
    // The cell index i wrapped into [0, n) and the shift (a multiple of size) of its image.
    static void wrap(int i, int n, double size, int& wrapped, double& shift) {
        if (i >= 0 && i < n) {
            wrapped = i, shift = 0;
        } else if (i < 0 && i >= -n) {
            wrapped = i + n, shift = -size;
        } else {
            const int m = ((i % n) + n) % n;
            wrapped = m, shift = static_cast<double>((i - m) / n) * size;
        }
    }

    double w_, h_, inv_cw_ = 1, inv_ch_ = 1;
    bool toroidal_;
    int nx_ = 1, ny_ = 1;
    std::vector<std::int32_t> head_;
    std::vector<Node> nodes_;
};

}  // namespace tessera::sampler
