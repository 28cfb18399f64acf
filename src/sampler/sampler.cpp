// thesis §3.2 Algorithm 1 (element distribution: Bridson-style active list, k = 30) and
// §3.3.3 Algorithm 2 (GenerateTrial) with the fill-rate class choice (eq. 3.8), the
// anisotropic multi-class metric (eq. 3.5–3.7), the symmetric conflict rule (eq. 3.4),
// background-grid acceleration (§3.3.4) and toroidal wrap (§3.2.2).
// Differences from the thesis, and why:
// - Besides eq. 3.4 a trial is rejected when its raw proxy overlaps an accepted one
//   (exact Perram–Wertheim test): the thesis metric is an approximation that lets
//   differently turned or sized ellipses overlap (its §3.3.2 says so).
// - Metric axes add the two proxies' sizes instead of averaging them (see metric.hpp).
// - GenerateTrial draws the trial uniformly from its acceptance region
//   {d(p,t) >= 1, d(t,p) >= 1, d(p,t) < 1.5 or d(t,p) < 1.5} directly (an annulus in
//   the frame of p or of t) instead of rejection from the square [-2r, 2r]^2: same
//   distribution, no wasted draws, and it also covers elongated metric ellipses.
// - A trial outside a non-toroidal domain counts as a failed attempt (the thesis loops),
//   so a domain smaller than a proxy cannot hang the sampler.
// - The search box covers the metric ellipses of both frames and the raw proxies'
//   Minkowski sum, not only the trial's ellipse: with the asymmetric metric a conflict
//   found by d(q, t) can lie outside the trial's own ellipse.
#include "sampler/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "sampler/background_grid.hpp"
#include "sampler/proxy_kernels.hpp"

namespace tessera::sampler {
namespace {

constexpr double kPi = 3.14159265358979323846;

void validate(const Domain& domain, const std::vector<ClassParams>& classes, const Options& options) {
    if (!(domain.width > 0) || !(domain.height > 0) || !std::isfinite(domain.width) || !std::isfinite(domain.height))
        throw Error("the sampling domain must have a positive, finite width and height");
    if (classes.empty()) throw Error("the sampler needs at least one class");
    if (options.k < 1) throw Error("the sampler needs k >= 1 attempts per active sample");
    for (std::size_t i = 0; i < classes.size(); ++i) {
        const auto& c = classes[i];
        const std::string which = "class " + std::to_string(i) + ": ";
        if (!(c.a > 0) || !(c.b > 0) || !std::isfinite(c.a) || !std::isfinite(c.b))
            throw Error(which + "proxy semi-axes must be positive and finite");
        if (!(c.spacing >= 1) || !std::isfinite(c.spacing)) throw Error(which + "spacing must be >= 1");
        if (!std::isfinite(c.angle_deg) || !std::isfinite(c.range_deg) || c.range_deg < 0)
            throw Error(which + "angle and range must be finite, the range >= 0");
    }
}

// Per class and per class pair constants, flat and indexed [i * n + j].
struct Tables {
    int n = 0;
    std::vector<double> ratio;
    std::vector<double> a, b;                // raw semi-axes
    std::vector<double> fixed_c, fixed_s;    // direction of Fixed classes
    std::vector<std::uint8_t> circle;        // a == b
    std::vector<double> raw_x, raw_y;        // half-extents of a box holding the raw proxy at any of its angles
    std::vector<double> axis_a, axis_b;      // metric ellipse axes a', b' of a pair (symmetric)
    std::vector<double> inv_a2, inv_b2;      // 1 / a'^2, 1 / b'^2
    std::vector<double> sum_a2;              // (a_i + a_j)^2 (circumscribed): beyond it raw proxies cannot overlap
    std::vector<std::uint8_t> exact;         // the pair needs the exact overlap test (not two circles)
    std::vector<double> partner_x, partner_y;  // [trial i * n + partner j]: half-extents of j's metric box
    std::vector<double> cell;                // per class: background grid cell size
};

// Half-extents of the axis-aligned box of an ellipse with axes (a, b) turned to (c, s).
inline double box_x(double a, double b, double c, double s) { return std::sqrt(a * a * c * c + b * b * s * s); }
inline double box_y(double a, double b, double c, double s) { return std::sqrt(a * a * s * s + b * b * c * c); }

Tables make_tables(const std::vector<ClassParams>& classes) {
    Tables t;
    t.n = static_cast<int>(classes.size());
    const int n = t.n;
    const RMatrix rm = build_r_matrix(r_diag_from_ratios(classes));
    for (const auto& c : classes) {
        t.ratio.push_back(c.ratio);
        t.a.push_back(c.a);
        t.b.push_back(c.b);
        t.circle.push_back(c.a == c.b);
        t.fixed_c.push_back(std::cos(c.angle_deg * kPi / 180));
        t.fixed_s.push_back(std::sin(c.angle_deg * kPi / 180));
    }
    // Half-extents of a box that holds an ellipse of class j with axes (ea, eb) at any
    // angle the class can take: its fixed box, else the circumscribed circle.
    const auto extent = [&](int j, double ea, double eb, bool x) {
        if (classes[j].orientation != Orientation::Fixed) return std::max(ea, eb);
        return x ? box_x(ea, eb, t.fixed_c[j], t.fixed_s[j]) : box_y(ea, eb, t.fixed_c[j], t.fixed_s[j]);
    };
    for (int j = 0; j < n; ++j) {
        t.raw_x.push_back(extent(j, t.a[j], t.b[j], true));
        t.raw_y.push_back(extent(j, t.a[j], t.b[j], false));
    }
    const std::size_t nn = static_cast<std::size_t>(n) * n;
    t.axis_a.resize(nn), t.axis_b.resize(nn), t.inv_a2.resize(nn), t.inv_b2.resize(nn);
    t.sum_a2.resize(nn), t.exact.resize(nn), t.partner_x.resize(nn), t.partner_y.resize(nn);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const std::size_t ij = static_cast<std::size_t>(i) * n + j;
            const Vec2 ax = metric_axes(i, j, rm, classes);
            t.axis_a[ij] = ax.x, t.axis_b[ij] = ax.y;
            t.inv_a2[ij] = 1 / (ax.x * ax.x), t.inv_b2[ij] = 1 / (ax.y * ax.y);
            const double reach = std::max(t.a[i], t.b[i]) + std::max(t.a[j], t.b[j]);
            t.sum_a2[ij] = reach * reach;
            t.exact[ij] = !(t.circle[i] && t.circle[j]);
            t.partner_x[ij] = extent(j, ax.x, ax.y, true);
            t.partner_y[ij] = extent(j, ax.x, ax.y, false);
        }
    // §3.2.1: cells of at most r_min / sqrt(2), r_min the smallest distance between two
    // centres in the grid. Each class has its own grid, so r_min is the class's own: the
    // minor axis of its metric ellipse with itself. A cell then holds at most one sample,
    // and a sparse class (large r^scale) is searched with few, large cells.
    for (int j = 0; j < n; ++j) {
        const std::size_t jj = static_cast<std::size_t>(j) * n + j;
        t.cell.push_back(std::min(t.axis_a[jj], t.axis_b[jj]) / std::sqrt(2.0));
    }
    return t;
}

// The accepted samples as flat arrays (the hot loop reads only these).
struct Store {
    std::vector<double> x, y, c, s;
    std::vector<kernel::Shape> shape;
    std::vector<int> cls;
    std::vector<double> angle;  // radians, for the output
};

// A trial: position, class, direction and raw shape.
struct Trial {
    double x, y, c, s, angle;
    int cls;
    kernel::Shape shape;
};

class Sampler {
public:
    Sampler(const Domain& d, const std::vector<ClassParams>& classes, Rng& rng, const Options& o)
        : domain_(d), classes_(classes), rng_(rng), options_(o), t_(make_tables(classes)), count_(t_.n, 0) {
        for (int j = 0; j < t_.n; ++j) grids_.emplace_back(d.width, d.height, bounded_cell(t_.cell[j]), d.toroidal);
    }

    std::vector<Sample> run();

private:
    double bounded_cell(double cell) const;
    int next_class() const;
    void draw_direction(int cls, Trial& t);
    bool generate_trial(std::int32_t p, Trial& t);
    bool conflicts(const Trial& t) const;
    bool pair_conflict(const Trial& t, double dx, double dy, int qc, double qcos, double qsin,
                       const kernel::Shape& qshape) const;
    void accept(const Trial& t);

    const Domain& domain_;
    const std::vector<ClassParams>& classes_;
    Rng& rng_;
    const Options& options_;
    Tables t_;
    std::vector<BackgroundGrid> grids_;  // one per class
    Store s_;
    std::vector<std::size_t> count_;
};

// Keeps a grid's memory bounded for tiny proxies in a big tile (its cells then hold lists).
double Sampler::bounded_cell(double cell) const {
    const double max_cells = 1 << 22;
    const double cells = (domain_.width / cell) * (domain_.height / cell);
    return cells > max_cells ? cell * std::sqrt(cells / max_cells) : cell;
}

// eq. 3.8: the class whose count is furthest below its target share, count_i / N_i with
// N_i proportional to ratio_i (N cancels); ties go to the lower class index.
int Sampler::next_class() const {
    int best = 0;
    double best_fill = static_cast<double>(count_[0]) / t_.ratio[0];
    for (int i = 1; i < t_.n; ++i) {
        const double fill = static_cast<double>(count_[i]) / t_.ratio[i];
        if (fill < best_fill) best = i, best_fill = fill;
    }
    return best;
}

void Sampler::draw_direction(int cls, Trial& t) {
    const ClassParams& c = classes_[cls];
    switch (c.orientation) {
        case Orientation::Fixed:
            t.c = t_.fixed_c[cls], t.s = t_.fixed_s[cls];
            t.angle = c.angle_deg * kPi / 180;
            return;
        case Orientation::Random: {
            // A uniform direction from a point uniform in the unit disc: no trigonometry in
            // the loop; the angle itself is computed only for accepted samples.
            double x, y, r2;
            do {
                x = rng_.uniform(-1, 1), y = rng_.uniform(-1, 1), r2 = x * x + y * y;
            } while (r2 > 1 || r2 < 1e-12);
            const double inv = 1 / std::sqrt(r2);
            t.c = x * inv, t.s = y * inv;
            t.angle = NAN;
            return;
        }
        case Orientation::Range:
            t.angle = (c.angle_deg + c.range_deg * (rng_.uniform() - 0.5)) * kPi / 180;
            t.c = std::cos(t.angle), t.s = std::sin(t.angle);
            return;
    }
}

// Algorithm 2: a trial of the next class around accepted sample p. Returns false if it
// fell outside a non-toroidal domain.
bool Sampler::generate_trial(std::int32_t p, Trial& t) {
    t.cls = next_class();
    draw_direction(t.cls, t);
    const double pc = s_.c[p], ps = s_.s[p];
    const std::size_t pair = static_cast<std::size_t>(s_.cls[p]) * t_.n + t.cls;
    const double A = t_.axis_a[pair], B = t_.axis_b[pair];
    const bool same_frame = (pc == t.c && ps == t.s) || A == B;
    double dx, dy;
    for (;;) {
        double ux, uy, r2;
        do {
            ux = rng_.uniform(-1.5, 1.5), uy = rng_.uniform(-1.5, 1.5), r2 = ux * ux + uy * uy;
        } while (r2 < 1 || r2 >= 2.25);
        // The union of the two annuli {1 <= d < 1.5} in p's and in t's frame (equal areas):
        // draw from either with probability 1/2, keep a point in both with probability 1/2.
        const bool in_t_frame = !same_frame && (rng_.next() & 1);
        const double fc = in_t_frame ? t.c : pc, fs = in_t_frame ? t.s : ps;
        dx = fc * A * ux - fs * B * uy;
        dy = fs * A * ux + fc * B * uy;
        if (same_frame) break;
        const double d2 = in_t_frame ? kernel::metric_d2(dx, dy, pc, ps, t_.inv_a2[pair], t_.inv_b2[pair])
                                     : kernel::metric_d2(dx, dy, t.c, t.s, t_.inv_a2[pair], t_.inv_b2[pair]);
        if (d2 < 1) continue;
        if (d2 < 2.25 && (rng_.next() & 1)) continue;
        break;
    }
    t.x = s_.x[p] + dx;
    t.y = s_.y[p] + dy;
    if (domain_.toroidal) {
        t.x -= domain_.width * std::floor(t.x / domain_.width);
        t.y -= domain_.height * std::floor(t.y / domain_.height);
        if (t.x >= domain_.width) t.x = 0;  // floor rounding of a tiny negative value
        if (t.y >= domain_.height) t.y = 0;
    } else if (t.x < 0 || t.y < 0 || t.x >= domain_.width || t.y >= domain_.height) {
        return false;
    }
    t.shape = kernel::shape(t_.a[t.cls], t_.b[t.cls], t.c, t.s);
    return true;
}

// eq. 3.4 on the metric, then the exact raw-proxy test; (dx, dy) = q - t.
inline bool Sampler::pair_conflict(const Trial& t, double dx, double dy, int qc, double qcos, double qsin,
                                   const kernel::Shape& qshape) const {
    const std::size_t pair = static_cast<std::size_t>(t.cls) * t_.n + qc;
    const double ia = t_.inv_a2[pair], ib = t_.inv_b2[pair];  // the pair's metric axes are symmetric
    if (ia == ib) return (dx * dx + dy * dy) * ia < 1 || (t_.exact[pair] && dx * dx + dy * dy < t_.sum_a2[pair] &&
                                                          kernel::ellipses_overlap(dx, dy, t.shape, qshape));
    if (kernel::metric_d2(dx, dy, t.c, t.s, ia, ib) < 1) return true;
    if (kernel::metric_d2(dx, dy, qcos, qsin, ia, ib) < 1) return true;
    return t_.exact[pair] && dx * dx + dy * dy < t_.sum_a2[pair] && kernel::ellipses_overlap(dx, dy, t.shape, qshape);
}

bool Sampler::conflicts(const Trial& t) const {
    const int c = t.cls;
    const double raw_x = box_x(t_.a[c], t_.b[c], t.c, t.s), raw_y = box_y(t_.a[c], t_.b[c], t.c, t.s);
    const auto test = [&](std::int32_t q, double sx, double sy) {
        return pair_conflict(t, s_.x[q] + sx - t.x, s_.y[q] + sy - t.y, s_.cls[q], s_.c[q], s_.s[q], s_.shape[q]);
    };
    for (int j = 0; j < t_.n; ++j) {
        const std::size_t cj = static_cast<std::size_t>(c) * t_.n + j;
        // Conflicts with class j lie in the trial's metric box, in j's metric box (the
        // asymmetric d(q, t) < 1), or in the raw Minkowski sum (box: sum of the raw boxes).
        const double hx = std::max({box_x(t_.axis_a[cj], t_.axis_b[cj], t.c, t.s), t_.partner_x[cj], raw_x + t_.raw_x[j]});
        const double hy = std::max({box_y(t_.axis_a[cj], t_.axis_b[cj], t.c, t.s), t_.partner_y[cj], raw_y + t_.raw_y[j]});
        if (j == c && domain_.toroidal && (2 * hx >= domain_.width || 2 * hy >= domain_.height)) {
            // A tile smaller than the exclusion zone: the trial can meet its own images.
            const int mx = static_cast<int>(std::ceil(hx / domain_.width));
            const int my = static_cast<int>(std::ceil(hy / domain_.height));
            for (int v = -my; v <= my; ++v)
                for (int u = -mx; u <= mx; ++u)
                    if ((u || v) && pair_conflict(t, u * domain_.width, v * domain_.height, c, t.c, t.s, t.shape))
                        return true;
        }
        if (grids_[j].visit(t.x - hx, t.y - hy, t.x + hx, t.y + hy, test)) return true;
    }
    return false;
}

void Sampler::accept(const Trial& t) {
    const auto index = static_cast<std::int32_t>(s_.x.size());
    s_.x.push_back(t.x), s_.y.push_back(t.y), s_.c.push_back(t.c), s_.s.push_back(t.s);
    s_.shape.push_back(t.shape);
    s_.cls.push_back(t.cls);
    s_.angle.push_back(std::isnan(t.angle) ? std::atan2(t.s, t.c) : t.angle);
    grids_[t.cls].insert(t.x, t.y, index);
    ++count_[t.cls];
    if (options_.progress && s_.x.size() % 4096 == 0) options_.progress(s_.x.size());
}

std::vector<Sample> Sampler::run() {
    // Algorithm 1, lines 7–9: the first sample, uniform in the domain.
    Trial first;
    first.cls = next_class();
    draw_direction(first.cls, first);
    first.x = rng_.uniform(0, domain_.width);
    first.y = rng_.uniform(0, domain_.height);
    first.shape = kernel::shape(t_.a[first.cls], t_.b[first.cls], first.c, first.s);
    if (!conflicts(first)) accept(first);  // only a tile smaller than the proxy rejects it

    std::vector<std::int32_t> active;
    if (!s_.x.empty()) active.push_back(0);
    Trial t;
    while (!active.empty()) {
        const std::size_t slot = rng_.below(active.size());
        const std::int32_t p = active[slot];
        bool found = false;
        for (int attempt = 0; attempt < options_.k && !found; ++attempt)
            found = generate_trial(p, t) && !conflicts(t);
        if (found) {
            active.push_back(static_cast<std::int32_t>(s_.x.size()));
            accept(t);
        } else {
            active[slot] = active.back();  // retire p in O(1)
            active.pop_back();
        }
    }
    if (options_.progress) options_.progress(s_.x.size());

    std::vector<Sample> out(s_.x.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const int c = s_.cls[i];
        out[i] = {{s_.x[i], s_.y[i]}, c, s_.angle[i], t_.a[c], t_.b[c]};
    }
    return out;
}

}  // namespace

std::vector<Sample> sample(const Domain& domain, const std::vector<ClassParams>& classes, Rng& rng,
                           const Options& options) {
    validate(domain, classes, options);
    double min_area = INFINITY;
    for (const auto& c : classes) min_area = std::min(min_area, kPi * c.a * c.b);
    if (domain.width * domain.height / min_area > static_cast<double>(options.max_samples))
        throw Error("the tile would hold more than " + std::to_string(options.max_samples) +
                    " elements; use bigger elements or a smaller tile");
    return Sampler(domain, classes, rng, options).run();
}

}  // namespace tessera::sampler
