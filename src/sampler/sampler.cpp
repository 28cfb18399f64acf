// thesis §3.2 Algorithm 1 (element distribution: Bridson-style active list) and §3.3.3
// Algorithm 2 (GenerateTrial) with the fill-rate class choice (eq. 3.8), the anisotropic
// multi-class metric (eq. 3.5–3.7), the symmetric conflict rule (eq. 3.4), background-grid
// acceleration (§3.3.4) and the wrap of §3.2.2, generalised to any repeat (repeat.hpp:
// lattices with a drop or brick shift, mirror repeats, bounded tiles).
// Differences from the thesis, and why:
// - Besides eq. 3.4 a trial is rejected when its raw proxy overlaps an accepted one
//   (exact Perram–Wertheim test): the thesis metric is an approximation that lets
//   differently turned or sized ellipses overlap (its §3.3.2 says so).
// - Metric axes add the two proxies' sizes instead of averaging them (see metric.hpp).
// - Active samples are taken first in, first out, and each one in turn until it is full:
//   it gets k = 16 trials in all (Options::k; 10 in anisotropic multi-class tiles, see
//   kTrialsAnisotropic), and kFallbackAttempts more for runner-up
//   classes, accepting every one that fits, then retires (the thesis picks a random
//   active sample and retires it after k = 30 misses in a row). Its trials turn by the
//   golden angle from a random start, so even a few of them spread evenly around it. The
//   same budget covers every sample about equally and fills tiles as densely
//   (bench_quality_bench, annulus R = 1.25: one class of circles rho 0.80, coverage 0.58
//   against 0.79 and 0.57 with the thesis's rule at k = 30) with 16 trials a sample instead of 36; and
//   neighbours are accepted close in time, so they lie close in memory.
// - GenerateTrial draws the trial from its acceptance region {d(p,t) >= 1, d(t,p) >= 1,
//   d(p,t) < R or d(t,p) < R} directly (an annulus in the frame of p or of t; its radius
//   uniform in [1, R), which needs no square root and measured as blue as uniform by
//   area) instead of rejection from the square [-2r, 2r]^2: no wasted draws,
//   and it also covers elongated metric ellipses. The annulus is narrower (R = 1.15 rather
//   than 2; 1.25 where class sizes differ by more than 1:2, see kOuter): denser tiles, as
//   blue.
// - Where no trial of the class furthest below its share fits around p, the runner-up
//   class gets trials of p's kFallbackAttempts (while its share stays within 2 %) before
//   p retires, so gaps too small for one class take another (issue 9 item 4). A p whose
//   runner-up is held back by that 2 % does not retire but waits until the active list is
//   empty, then gets its trials again with the shares free: mixed sizes 1:10 (r = 0.2 and
//   2 mm, 100:1, 8 seeds) left 0.04-1.6 % of the tile free for a small element, in holes
//   of several mm beside the big ones; now 0.04-0.06 % (tests/sampler/mixed_sizes_test.cpp).
// - A density map (density_map.hpp) scales the metric exclusion of its classes by the
//   mean of the two samples' factors, and the trial annulus by the parent's.
// - A trial outside a bounded tile counts as a failed attempt (the thesis loops), so a
//   tile smaller than a proxy cannot hang the sampler.
// - Conflicts are checked against the images of the accepted samples and of the trial
//   itself under the repeat, not only toroidal shifts: under a mirror repeat a trial near
//   an edge meets its own reflection, which keeps proxies off mirror edges.
// - Conflict search (§3.3.4): the thesis searches the grid cells under each trial's
//   bounding box. All trials around one active sample p lie within a known distance of
//   it, so we gather the samples within that distance plus the pair's reach once per
//   active sample (gather), narrow that list to the ones a trial of the current class can
//   meet (select), add what p itself accepts to both, and test each trial against the
//   short list, four centre distances at a time (for classes whose pairs are all circles
//   that test is the whole test: by_reach). The reach covers the metric ellipses of
//   both frames and the raw proxies, not only the trial's ellipse: with the asymmetric
//   metric a conflict found by d(q, t) can lie outside the trial's own ellipse.
// - The background grid's cells are sized for speed, not by r_min / sqrt(2) (see
//   make_tables). It holds only sample numbers; the result is the sampler's store, and
//   directions are derived, not stored, for Fixed and Flow classes (hot()), and kept as
//   two-byte codes (directions.hpp) for Random and Range ones: at 1 M samples 36-39 bytes
//   a sample in all, 32 of them the result, against 81 with float positions in the grid
//   and every direction stored (bench_sampler_bench).
#include "sampler/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <string>

#include "core/error.hpp"
#include "sampler/background_grid.hpp"
#include "sampler/directions.hpp"
#include "sampler/proxy_kernels.hpp"

namespace tessera::sampler {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A class other than the one furthest below its share may fill a gap while its own share
// stays within this factor of that class's (count / ratio): fuller tiles, ratios within 2 %.
constexpr double kShareTolerance = 1.02;
// Trials for runner-up classes per active sample p, besides its k: 5 of them fill gaps too
// small for the wanted class (30 cost a third more time for +0.01 coverage).
constexpr int kFallbackAttempts = 5;
// Outer radius R of the trial annulus 1 <= d < R (metric units; Bridson uses 2, the first
// tile 1.5). Closer trials pack denser: with one class of circles R = 1.25 covered 0.57 of
// the tile against 0.52 for 1.5, the low-frequency power as low and the spectrum's peak
// only from 2.1 to 2.4; R = 1.15 covers 0.597 against 0.575 for 1.25, rho 0.811 against
// 0.796 (bench_quality_bench, 20 seeds), as blue (low-frequency power 0.041 against
// 0.043) and as fast (bench_sampler_bench); 3 equal classes and sizes 1:1.5 or 1:2 gain
// as much. Where class sizes differ more, a narrow annulus gathers the big elements in
// bands along the growing front with few between them: low-frequency power of the union
// +17 % for sizes 1:3 (9 small to 1 big; ellipses +6 %), +20 % for 1:5, x 3 for 1:10 (100
// to 1: 3.7 -> 11.5, the big class's 0.23 -> 0.52, 5 seeds), for 0.01-0.03 more coverage.
// So R = kOuter when the classes' spaced sizes s sqrt(a b) lie within kSizeSpread of each
// other, kOuterMixedSizes otherwise.
constexpr double kOuter = 1.15, kOuterMixedSizes = 1.25, kSizeSpread = 2;
// Tiles of several classes, not all circles (Tables::anisotropic): 10 of every 16 trials.
// There 95 % of the 21 trials per accepted sample (k = 16) are rejected; with 10 of every
// 16 trials and R = 1.15 (against 16 and R = 1.25), bench_sampler_bench's 6 classes with
// flow measured 321-345 k samples/s against 252-280 k, and bench_quality_bench (20 seeds)
// coverage 0.410 against 0.412, union rho 0.413 against 0.414, class rho as high, the
// union's low-frequency power 0.186 against 0.163 (white noise: 1); 3 randomly turned
// classes (10 seeds) coverage 0.350 against 0.357. The narrower annulus alone fills denser
// and the fewer trials alone sparser (10 seeds: R = 1.15 at k = 16 0.423, k = 12 at
// R = 1.25 0.405).
constexpr int kTrialsAnisotropic = 10, kTrialsPer = 16;  // of every kTrialsPer of Options::k
// The trials around one pick turn by the golden angle from a random start: directions
// spread evenly over the circle for any number of trials (cf. Roberts' stratified ring).
constexpr double kGoldenCos = -0.73736887807831990, kGoldenSin = 0.67549029426152360;  // 2 pi (1 - 1/phi)

void validate(const Repeat& repeat, const std::vector<ClassParams>& classes, const Options& options) {
    if (!(repeat.width > 0) || !(repeat.height > 0) || !std::isfinite(repeat.width) || !std::isfinite(repeat.height))
        throw Error("the sampling domain must have a positive, finite width and height");
    if (classes.empty()) throw Error("the sampler needs at least one class");
    for (const auto& c : classes)
        if (c.orientation == Orientation::Flow && !options.flow) throw Error("a flow class needs a flow field");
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
    bool anisotropic = false;  // several classes, not all circles (kTrialsAnisotropic)
    double outer = kOuter;     // the trial annulus 1 <= d < outer
    std::vector<double> ratio;
    std::vector<double> a, b;                // raw semi-axes
    std::vector<double> fixed_c, fixed_s;    // direction of Fixed classes
    std::vector<double> fixed_rad;           // their angle
    std::vector<std::uint8_t> circle;        // a == b
    std::vector<double> axis_a, axis_b;      // metric ellipse axes a', b' of a pair (symmetric)
    std::vector<double> inv_a2, inv_b2;      // 1 / a'^2, 1 / b'^2
    std::vector<double> sum_a2;              // (a_i + a_j)^2 (circumscribed): beyond it raw proxies cannot overlap
    std::vector<double> reach;               // beyond this centre distance a pair cannot conflict at all
    std::vector<std::uint8_t> exact;         // the pair needs the exact overlap test (not two circles)
    // Per class i: every pair (i, j) conflicts exactly when its centres are closer than its
    // reach (two circles whose metric circle holds the raw ones), without a density map.
    std::vector<std::uint8_t> by_reach;
    std::vector<double> conflict_x, conflict_y;  // [trial i * n + partner j]: half-extents of the box of
                                                 // offsets q - t at which they can conflict, any angles
    double cell = 1;                         // background grid cell size
    // [active class i * n + class j]: beyond this centre distance a sample of class j
    // cannot conflict with any trial around a sample of class i (density factor 1).
    std::vector<double> gather_radius;
    std::vector<double> gather_max;          // per active class i: the largest of its gather_radius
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
        t.fixed_rad.push_back(c.angle_deg * kPi / 180);
        t.anisotropic |= n > 1 && c.a != c.b;
    }
    double smallest = INFINITY, largest = 0;
    for (const auto& c : classes) {
        const double size = c.spacing * std::sqrt(c.a * c.b);
        smallest = std::min(smallest, size), largest = std::max(largest, size);
    }
    if (largest > kSizeSpread * smallest) t.outer = kOuterMixedSizes;
    // Half-extents of a box that holds an ellipse of class j with axes (ea, eb) at any
    // angle the class can take: its fixed box, else the circumscribed circle.
    const auto extent = [&](int j, double ea, double eb, bool x) {
        if (classes[j].orientation != Orientation::Fixed) return std::max(ea, eb);
        return x ? box_x(ea, eb, t.fixed_c[j], t.fixed_s[j]) : box_y(ea, eb, t.fixed_c[j], t.fixed_s[j]);
    };
    const std::size_t nn = static_cast<std::size_t>(n) * n;
    t.axis_a.resize(nn), t.axis_b.resize(nn), t.inv_a2.resize(nn), t.inv_b2.resize(nn);
    t.sum_a2.resize(nn), t.reach.resize(nn), t.exact.resize(nn), t.conflict_x.resize(nn), t.conflict_y.resize(nn);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const std::size_t ij = static_cast<std::size_t>(i) * n + j;
            const Vec2 ax = metric_axes(i, j, rm, classes);
            t.axis_a[ij] = ax.x, t.axis_b[ij] = ax.y;
            t.inv_a2[ij] = 1 / (ax.x * ax.x), t.inv_b2[ij] = 1 / (ax.y * ax.y);
            const double reach = std::max(t.a[i], t.b[i]) + std::max(t.a[j], t.b[j]);
            t.sum_a2[ij] = reach * reach;
            t.reach[ij] = std::max({ax.x, ax.y, reach});
            t.exact[ij] = !(t.circle[i] && t.circle[j]);
            // A conflict is d(t, q) < 1 (t's metric ellipse), d(q, t) < 1 (q's), or raw
            // overlap (Minkowski sum: its box is the sum of the raw boxes).
            for (const bool x : {true, false}) {
                const double e = std::max({extent(i, ax.x, ax.y, x), extent(j, ax.x, ax.y, x),
                                           extent(i, t.a[i], t.b[i], x) + extent(j, t.a[j], t.b[j], x)});
                (x ? t.conflict_x : t.conflict_y)[ij] = e;
            }
        }
    for (int i = 0; i < n; ++i) {
        bool all = true;
        for (int j = 0; j < n; ++j) {
            const std::size_t ij = static_cast<std::size_t>(i) * n + j;
            all &= !t.exact[ij] && t.reach[ij] == t.axis_a[ij];
        }
        t.by_reach.push_back(all);
    }
    // §3.2.1 bounds cells by r_min / sqrt(2) (r_min the smallest centre distance) so that
    // a cell holds at most one sample. Our cells hold lists, so we size them for speed
    // instead: one grid for all classes (a gather visits each cell once, not once per
    // class), with cells of twice the geometric-mean radius of the smallest class's
    // exclusion ellipse with itself, a few samples per cell. The thesis's bound leaves
    // most cells empty for a sparse class or an elongated proxy, and a visit costs more
    // per cell than per sample: with it, bench_sampler_bench measured about 8 % fewer
    // samples/s for one class of circles and 25 % fewer for 6 anisotropic classes
    // (with a grid per class then); half or 1.5 times the cell measured within 3 %.
    t.cell = INFINITY;
    for (int j = 0; j < n; ++j) {
        const std::size_t jj = static_cast<std::size_t>(j) * n + j;
        t.cell = std::min(t.cell, 2.0 * std::sqrt(t.axis_a[jj] * t.axis_b[jj]));
    }
    t.gather_radius.assign(nn, 0);
    for (int i = 0; i < n; ++i)
        for (int c = 0; c < n; ++c)
            for (int j = 0; j < n; ++j) {
                const std::size_t ic = static_cast<std::size_t>(i) * n + c, cj = static_cast<std::size_t>(c) * n + j;
                const double r = t.outer * std::max(t.axis_a[ic], t.axis_b[ic]) + t.reach[cj];
                t.gather_radius[static_cast<std::size_t>(i) * n + j] = std::max(t.gather_radius[static_cast<std::size_t>(i) * n + j], r);
            }
    for (int i = 0; i < n; ++i)
        t.gather_max.push_back(*std::max_element(t.gather_radius.begin() + static_cast<std::ptrdiff_t>(i) * n,
                                                 t.gather_radius.begin() + static_cast<std::ptrdiff_t>(i + 1) * n));
    return t;
}

// What the conflict test reads of an accepted sample.
struct Hot {
    double x, y, c, s;  // centre and direction
    int cls;
};

// A trial: offset (dx, dy) from the active sample p it was drawn around and direction
// (c, s), both in the frame of p's copy of the tile; class and raw shape in that frame;
// its point (x, y) in the tile and the image `image` of the tile that maps it back.
struct Trial {
    double x, y, dx, dy, c, s, angle;
    double f;  // density factor at the trial (1 without a density map)
    int cls;
    DirectionCode code;  // Random and Range: (c, s) = direction(code), in the trial's copy
    kernel::Shape shape;
    Image image;
};

// An image of an accepted sample near the active one: position relative to it, direction
// in its frame, density factor and class.
struct Near {
    double x, y, c, s, f;
    std::int32_t cls;
};

// The images that trials of one class can conflict with, structure of arrays so that the
// first test of conflicts() (centre distance against the pair's reach) runs over four at a
// time: position relative to the active sample, the square of its pair's reach; then
// direction in its frame, density factor and class for the exact test. Padded to a
// multiple of four with entries that never conflict.
struct NearList {
    std::vector<double> x, y, reach2;
    struct Detail {
        double c, s, f;
        std::int32_t cls;
    };
    std::vector<Detail> detail;
    std::size_t count = 0;  // entries before the padding
    // Room for n entries (and padding), none yet.
    void reset(std::size_t n) {
        room(n);
        count = 0;
        pad();
    }
    void room(std::size_t n) {
        if (x.size() < n + 4) x.resize(n + 4), y.resize(n + 4), reach2.resize(n + 4), detail.resize(n + 4);
    }
    // Adds an entry in place of padding.
    void add(double qx, double qy, double r2, const Detail& d) {
        room(2 * (count + 1));
        x[count] = qx, y[count] = qy, reach2[count] = r2, detail[count] = d;
        ++count;
        pad();
    }
    // Entries up to the next multiple of four that never conflict.
    void pad() {
        for (std::size_t i = count; i < padded(); ++i) x[i] = y[i] = 0, reach2[i] = -1, detail[i] = {1, 0, 1, 0};
    }
    std::size_t padded() const { return (count + 3) & ~std::size_t{3}; }
};

// The most samples of class cls (all classes: -1) the tile can hold: their raw proxies are
// disjoint. Capped at max_samples.
std::size_t capacity(const Repeat& r, const std::vector<ClassParams>& classes, std::size_t max_samples, int cls) {
    double least = INFINITY;
    for (std::size_t i = 0; i < classes.size(); ++i)
        if (cls < 0 || static_cast<int>(i) == cls) least = std::min(least, kPi * classes[i].a * classes[i].b);
    return static_cast<std::size_t>(std::min(r.area() / least, static_cast<double>(max_samples))) + 16;
}

// Random and Range samples keep their direction as a code (directions.hpp); the others
// derive theirs (Sampler::hot()).
bool keeps_direction(Orientation o) { return o == Orientation::Random || o == Orientation::Range; }

class Sampler {
public:
    Sampler(const Repeat& r, const std::vector<ClassParams>& classes, Rng& rng, const Options& o)
        : repeat_(r), classes_(classes), rng_(rng), options_(o), t_(make_tables(classes)),
          grid_(r.width, r.height, bounded_cell(r, t_.cell)), count_(t_.n, 0) {
        const std::size_t most = capacity(r, classes, o.max_samples, -1);
        out_.reserve(most);
        grid_.reserve(most);
        for (const auto& c : classes) keep_dir_ |= keeps_direction(c.orientation);
        if (keep_dir_) dir_.reserve(most);
        if (o.density) fmax_ = std::max(1.0, o.density->max_factor());
        for (double& r : t_.gather_radius) r *= fmax_;
        for (double& r : t_.gather_max) r *= fmax_;
    }

    std::vector<Sample> run();

private:
    static double bounded_cell(const Repeat& r, double cell);
    Hot hot(std::int32_t i) const;
    int next_class() const;
    void draw_direction(int cls, Trial& t);
    bool generate_trial(Trial& t);
    bool place(double px, double py, Trial& t);
    void orient(Trial& t);
    bool try_class(std::int32_t p, int cls, int& attempts, Trial& t);
    int runner_up(int wanted) const;
    void gather(std::int32_t p);
    void select(std::int32_t p, int cls);
    void add_near(const Near& q) {
        if (near_count_ == near_.size()) near_.resize(2 * near_count_ + 64);
        near_[near_count_++] = q;
    }
    bool self_conflict(const Trial& t) const;
    bool conflicts(const Trial& t) const;
    bool pair_conflict(const Trial& t, double dx, double dy, int qc, double qcos, double qsin, double qf) const;
    double density_at(int cls, double x, double y) const {
        return options_.density && classes_[cls].follows_density ? options_.density->factor({x, y}) : 1.0;
    }
    void accept(const Trial& t);

    const Repeat& repeat_;
    const std::vector<ClassParams>& classes_;
    Rng& rng_;
    const Options& options_;
    Tables t_;
    double fmax_ = 1;  // the largest density factor: conflict boxes grow by it
    // The accepted samples in acceptance order: the result itself, and the grid that finds
    // them. Reserved for as many as the tile can hold (disjoint raw
    // proxies): capacity never touched costs no memory, and the vectors never move.
    std::vector<Sample> out_;
    BackgroundGrid grid_;
    std::vector<DirectionCode> dir_;  // per sample, when a class is Random or Range: its direction (hot())
    std::vector<Near> near_;                   // gather(): samples around the active one,
    std::size_t near_count_ = 0;               // the first near_count_ of near_ (no reallocation per sample)
    std::vector<std::int32_t> rough_;          // gather()'s scratch
    NearList cand_;                            // select(): those a trial of class cand_cls_ can meet
    int cand_cls_ = -1;                        // -1: none selected since the last gather
    bool cand_by_reach_ = false;               // a trial conflicts with those within their reach
    Vec2 flow_p_;                              // the flow field at the gathered sample
    std::int32_t gathered_ = -1;               // ... around this one
    bool gathered_inside_ = false;             // its gather disc lies inside the tile (no other images)
    int next_class_ = 0;                       // next_class() for the current counts
    double sweep_c_ = 1, sweep_s_ = 0;         // the direction of the last trial around the pick
    Hot from_;                                 // the gathered sample
    bool keep_dir_ = false;                    // dir_ is kept
    std::vector<std::size_t> count_;
};

// Keeps the grid's memory bounded for tiny proxies in a big tile (its cells then hold lists).
double Sampler::bounded_cell(const Repeat& r, double cell) {
    const double max_cells = 1 << 22;
    const double cells = (r.width / cell) * (r.height / cell);
    return cells > max_cells ? cell * std::sqrt(cells / max_cells) : cell;
}

// Accepted sample i as the conflict tests read it, its direction bit for bit as its trial
// had it: a Fixed class has its own in the tile (orient() turns mirrored trials back to
// it), a Flow class the field's at the sample's point turned by the class's angle (as
// orient() made it); only Random and Range samples keep theirs, as a code of
// directions.hpp in dir_ (two bytes; the cosine and sine of the written angle would differ
// in the last bits, and a sincos per gathered sample cost 10 % of the speed of 6 randomly
// turned classes).
Hot Sampler::hot(std::int32_t i) const {
    const Sample& q = out_[i];
    Hot h{q.p.x, q.p.y, t_.fixed_c[q.cls], t_.fixed_s[q.cls], q.cls};
    switch (classes_[q.cls].orientation) {
        case Orientation::Fixed:
            break;
        case Orientation::Flow: {
            const Vec2 f = options_.flow->at(q.p);
            const double c = h.c, s = h.s;
            h.c = c * f.x - s * f.y, h.s = s * f.x + c * f.y;
            break;
        }
        case Orientation::Random:
        case Orientation::Range: {
            const Vec2 d = direction(dir_[i]);
            h.c = d.x, h.s = d.y;
            break;
        }
    }
    return h;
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
            t.angle = t_.fixed_rad[cls];
            return;
        case Orientation::Random:
        case Orientation::Range: {
            // One of 2^16 directions (directions.hpp): uniform, or nearest to a uniform angle
            // of the range; no trigonometry in the loop.
            t.code = c.orientation == Orientation::Random
                         ? static_cast<DirectionCode>(rng_.next() >> 48)
                         : direction_code((c.angle_deg + c.range_deg * (rng_.uniform() - 0.5)) * kPi / 180);
            const Vec2 d = direction(t.code);
            t.c = d.x, t.s = d.y, t.angle = NAN;
            return;
        }
        case Orientation::Flow:  // set by generate_trial and place() from the field
            t.c = 1, t.s = 0, t.angle = NAN;
            return;
    }
}

// Algorithm 2: a trial of the next class around the gathered sample. Returns false if a
// bounded tile does not take it.
bool Sampler::generate_trial(Trial& t) {
    t.cls = next_class_;
    draw_direction(t.cls, t);
    const Hot& from = from_;
    if (classes_[t.cls].orientation == Orientation::Flow) {  // a proposal: place() takes the field at t
        const Vec2 f = flow_p_;
        const double c = t_.fixed_c[t.cls], s = t_.fixed_s[t.cls];
        t.c = c * f.x - s * f.y, t.s = s * f.x + c * f.y;
    }
    const double pc = from.c, ps = from.s;
    const std::size_t pair = static_cast<std::size_t>(from.cls) * t_.n + t.cls;
    // The parent's density factor scales the annulus (as far as the pair's axes: A, B).
    const double fp = density_at(from.cls, from.x, from.y), inv_fp2 = 1 / (fp * fp);
    const double A = fp * t_.axis_a[pair], B = fp * t_.axis_b[pair];
    const bool same_frame = (pc == t.c && ps == t.s) || A == B;
    double dx, dy;
    for (;;) {
        // The next direction of the pick's sweep, and a radius uniform by area in [1, R):
        // 32 random bits for it, two more for the coin flips.
        const double c = sweep_c_ * kGoldenCos - sweep_s_ * kGoldenSin;
        sweep_s_ = sweep_s_ * kGoldenCos + sweep_c_ * kGoldenSin, sweep_c_ = c;
        const std::uint64_t bits = rng_.next();
        const double r = 1 + static_cast<double>(bits >> 32) * ((t_.outer - 1) / 4294967296.0);
        const double ux = r * sweep_c_, uy = r * sweep_s_;
        // The union of the two annuli {1 <= d < R} in p's and in t's frame (equal areas):
        // draw from either with probability 1/2, keep a point in both with probability 1/2.
        const bool in_t_frame = !same_frame && (bits & 1);
        const double fc = in_t_frame ? t.c : pc, fs = in_t_frame ? t.s : ps;
        dx = fc * A * ux - fs * B * uy;
        dy = fs * A * ux + fc * B * uy;
        if (same_frame) break;
        const double d2 = inv_fp2 * (in_t_frame ? kernel::metric_d2(dx, dy, pc, ps, t_.inv_a2[pair], t_.inv_b2[pair])
                                                : kernel::metric_d2(dx, dy, t.c, t.s, t_.inv_a2[pair], t_.inv_b2[pair]));
        if (d2 < 1) continue;
        if (d2 < t_.outer * t_.outer && (bits & 2)) continue;
        break;
    }
    t.dx = dx, t.dy = dy;
    return place(from.x + dx, from.y + dy, t);
}

// The trial's point in the tile for its plane point (px, py) and direction; false when a
// bounded tile does not take it (centre outside, or with clip = inside the proxy).
bool Sampler::place(double px, double py, Trial& t) {
    const double W = repeat_.width, H = repeat_.height;
    // A trial is at most a few proxies from p, inside the tile: most need no wrap.
    if (!repeat_.periodic || (px >= 0 && py >= 0 && px < W && py < H)) {
        t.x = px, t.y = py, t.image = Image{};
    } else {
        const Vec2 q = repeat_.canonical({px, py}, &t.image);
        t.x = q.x, t.y = q.y;
    }
    orient(t);
    t.f = density_at(t.cls, t.x, t.y);
    if (repeat_.periodic) return true;
    if (repeat_.clip == Clip::Inside) {
        const double ex = std::sqrt(t.shape.s11), ey = std::sqrt(t.shape.s22);  // the proxy's box
        return px >= ex && py >= ey && px <= W - ex && py <= H - ey;
    }
    return px >= 0 && py >= 0 && px < W && py < H;
}

// The trial's final direction and shape. A Flow trial takes the field's direction at its
// point (in the tile, turned into the frame of its copy); a Fixed or Range trial drawn in
// a mirrored copy is turned so that it has its class's angle in the tile.
void Sampler::orient(Trial& t) {
    if (classes_[t.cls].orientation == Orientation::Flow) {
        const Vec2 f = options_.flow->at({t.x, t.y});
        const double c = t_.fixed_c[t.cls], s = t_.fixed_s[t.cls];  // the class's turn from the field
        const Vec2 d{c * f.x - s * f.y, s * f.x + c * f.y};
        t.c = t.image.sx * d.x, t.s = t.image.sy * d.y, t.angle = NAN;
    } else if ((t.image.sx < 0 || t.image.sy < 0) && classes_[t.cls].orientation != Orientation::Random) {
        t.c *= t.image.sx, t.s *= t.image.sy;
        if (keeps_direction(classes_[t.cls].orientation)) t.code = reflect(t.code, t.image.sx, t.image.sy);  // Range
        else t.angle = t.image.angle(t.angle);
    }
    t.shape = kernel::shape(t_.a[t.cls], t_.b[t.cls], t.c, t.s);
}

// eq. 3.4 on the metric, then the exact raw-proxy test; (dx, dy) = q - t.
// qf: q's density factor; the pair's exclusion scales by the mean of the two factors.
inline bool Sampler::pair_conflict(const Trial& t, double dx, double dy, int qc, double qcos, double qsin,
                                   double qf) const {
    const std::size_t pair = static_cast<std::size_t>(t.cls) * t_.n + qc;
    const double d2 = dx * dx + dy * dy;
    const double ia = t_.inv_a2[pair], ib = t_.inv_b2[pair];  // the pair's metric axes are symmetric
    const double f = 0.5 * (t.f + qf), f2 = f * f;
    if (ia == ib) {  // d2 < f2 a'^2: in the form conflicts() tests for by_reach classes
        if (d2 < f2 * (t_.axis_a[pair] * t_.axis_a[pair])) return true;
    } else if (kernel::metric_d2(dx, dy, t.c, t.s, ia, ib) < f2 || kernel::metric_d2(dx, dy, qcos, qsin, ia, ib) < f2) {
        return true;
    }
    return t_.exact[pair] && d2 < t_.sum_a2[pair] &&
           kernel::ellipses_overlap(dx, dy, t.shape, kernel::shape(t_.a[qc], t_.b[qc], qcos, qsin));
}

// The samples that trials of any class around p can conflict with: trials lie within
// outer fmax max(a', b') of p (either frame's annulus), and conflict only within the
// pair's reach of the trial. Gathered once per active sample, for all its trials.
void Sampler::gather(std::int32_t p) {
    near_count_ = 0;
    const Hot from = from_ = hot(p);
    gathered_ = p;
    if (options_.flow) flow_p_ = options_.flow->at({from.x, from.y});
    // One box for every class, then each neighbour's own radius.
    const double* radius = t_.gather_radius.data() + static_cast<std::size_t>(from.cls) * t_.n;
    const double keep = t_.gather_max[from.cls];
    const double x0 = from.x - keep, y0 = from.y - keep, x1 = from.x + keep, y1 = from.y + keep;
    gathered_inside_ = !repeat_.periodic || (x0 > 0 && y0 > 0 && x1 < repeat_.width && y1 < repeat_.height);
    // Per copy of the tile that meets the box (normally the tile alone), in two passes,
    // both branch free (each passes about half of what it sees, at random, which a branch
    // would mispredict): the distance test on the result's positions collects indices, so
    // that the direction lookups' cache misses are independent loads; the second pass
    // writes each kept sample to the list.
    repeat_.images(x0, y0, x1, y1, [&](const Image& im) {
        const Vec2 a = im.unapply({x0, y0}), b = im.unapply({x1, y1});
        std::size_t count = 0;
        grid_.visit(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y), [&](std::int32_t i) {
            const Sample& q = out_[i];
            const Vec2 at = im.apply(q.p);
            const double dx = at.x - from.x, dy = at.y - from.y;
            if (count == rough_.size()) rough_.resize(2 * count + 64);
            rough_[count] = i;
            count += dx * dx + dy * dy < radius[q.cls] * radius[q.cls];
            return false;
        });
        if (near_.size() < near_count_ + count) near_.resize(2 * (near_count_ + count));
        for (std::size_t k = 0; k < count; ++k) {
            const Hot q = hot(rough_[k]);
            const Vec2 at = im.apply({q.x, q.y});
            near_[near_count_++] = {at.x - from.x, at.y - from.y, im.sx * q.c, im.sy * q.s, density_at(q.cls, q.x, q.y), q.cls};
        }
    });
    cand_cls_ = -1;
}

// The gathered samples that trials of class cls can conflict with, with the pair's reach.
void Sampler::select(std::int32_t p, int cls) {
    cand_.reset(near_count_);
    cand_cls_ = cls;
    const std::size_t pair = static_cast<std::size_t>(out_[p].cls) * t_.n + cls;
    const double outer = t_.outer * fmax_ * std::max(t_.axis_a[pair], t_.axis_b[pair]);
    const double* reach_of = t_.reach.data() + static_cast<std::size_t>(cls) * t_.n;
    // Branch free: each entry is written at the end and kept by counting it (whether a
    // neighbour is kept is as good as random, so a branch would mispredict often).
    std::size_t count = 0;
    for (std::size_t i = 0; i < near_count_; ++i) {
        const Near& q = near_[i];
        const double reach = fmax_ * reach_of[q.cls], keep = outer + reach;
        cand_.x[count] = q.x, cand_.y[count] = q.y, cand_.reach2[count] = reach * reach;
        cand_.detail[count] = {q.c, q.s, q.f, q.cls};
        count += q.x * q.x + q.y * q.y < keep * keep;
    }
    cand_.count = count;
    cand_.pad();
    cand_by_reach_ = !options_.density && t_.by_reach[cls];
}

// The trial against its own images: near a mirror edge, or in a tile smaller than the
// exclusion zone. (x, y) and the images are in the tile's own frame; directions and
// offsets are then mapped into the trial's frame by t.image.
bool Sampler::self_conflict(const Trial& t) const {
    if (!repeat_.periodic) return false;
    const std::size_t cc = static_cast<std::size_t>(t.cls) * t_.n + t.cls;
    const double hx = fmax_ * t_.conflict_x[cc], hy = fmax_ * t_.conflict_y[cc];
    if (t.x > hx && t.y > hy && t.x < repeat_.width - hx && t.y < repeat_.height - hy) return false;
    const Image& ti = t.image;
    const double c0 = ti.sx * t.c, s0 = ti.sy * t.s;  // the trial's direction in the tile
    bool hit = false;
    repeat_.images(t.x - hx, t.y - hy, t.x + hx, t.y + hy, [&](const Image& im) {
        if (hit || im.identity()) return;
        // The image's offset and direction in the tile's frame, then in the trial's.
        const Vec2 at = im.apply({t.x, t.y});
        const double dx = ti.sx * (at.x - t.x), dy = ti.sy * (at.y - t.y);
        hit = pair_conflict(t, dx, dy, t.cls, ti.sx * im.sx * c0, ti.sy * im.sy * s0, t.f);
    });
    return hit;
}

// Up to `attempts` trials of class cls around p; true with the first that fits, in t.
bool Sampler::try_class(std::int32_t p, int cls, int& attempts, Trial& t) {
    next_class_ = cls;
    if (gathered_ != p) {
        // A uniform start direction for the sweep (a point uniform in the unit disc).
        double x, y, r2;
        do {
            x = rng_.uniform(-1, 1), y = rng_.uniform(-1, 1), r2 = x * x + y * y;
        } while (r2 > 1 || r2 < 1e-12);
        sweep_c_ = x / std::sqrt(r2), sweep_s_ = y / std::sqrt(r2);
        gather(p);
    }
    if (cand_cls_ != cls) select(p, cls);
    while (attempts > 0) {
        --attempts;
        if (generate_trial(t) && !conflicts(t)) return true;
    }
    return false;
}

// The class second furthest below its share (ties to the lower index).
int Sampler::runner_up(int wanted) const {
    int best = -1;
    for (int i = 0; i < t_.n; ++i)
        if (i != wanted && (best < 0 || count_[i] * t_.ratio[best] < count_[best] * t_.ratio[i])) best = i;
    return best;
}

// IsConflict: the trial against the gathered samples (and its own images).
bool Sampler::conflicts(const Trial& t) const {
    const double *x = cand_.x.data(), *y = cand_.y.data(), *reach2 = cand_.reach2.data();
    if (cand_by_reach_) {  // circles: the first test is the whole test
        for (std::size_t i = 0; i < cand_.padded(); i += 4) {
            bool any = false;
            for (int k = 0; k < 4; ++k) {
                const double dx = x[i + k] - t.dx, dy = y[i + k] - t.dy;
                any |= dx * dx + dy * dy < reach2[i + k];
            }
            if (any) return true;
        }
        return self_conflict(t);
    }
    for (std::size_t i = 0; i < cand_.padded(); i += 4) {
        // Branch free over four, the close ones as bits: the loop over them then branches
        // once per close one, not once per entry on a bit as good as random.
        unsigned close = 0;
        for (int k = 0; k < 4; ++k) {
            const double dx = x[i + k] - t.dx, dy = y[i + k] - t.dy;
            close |= unsigned{dx * dx + dy * dy < reach2[i + k]} << k;
        }
        for (; close; close &= close - 1) {
            const std::size_t j = i + static_cast<std::size_t>(__builtin_ctz(close));
            const NearList::Detail& q = cand_.detail[j];
            if (pair_conflict(t, x[j] - t.dx, y[j] - t.dy, q.cls, q.c, q.s, q.f)) return true;
        }
    }
    return self_conflict(t);
}

void Sampler::accept(const Trial& t) {
    // The direction in the tile: the trial's frame mapped back (a reflection is its own inverse).
    const double c = t.image.sx * t.c, s = t.image.sy * t.s;
    const bool coded = keeps_direction(classes_[t.cls].orientation);
    const DirectionCode code = coded ? reflect(t.code, t.image.sx, t.image.sy) : 0;  // in the tile
    const double angle = coded ? direction_angle(code) : std::isnan(t.angle) ? std::atan2(s, c) : t.image.angle(t.angle);
    grid_.insert(t.x, t.y);  // item out_.size()
    out_.push_back({{t.x, t.y}, t.cls, angle});
    if (keep_dir_) dir_.push_back(code);
    // Trials keep coming around the same active sample: add this one to its list, unless
    // images of it might lie near too (then gather again).
    // (The trial was of class cand_cls_.)
    if (gathered_inside_ && gathered_ >= 0) {
        add_near({t.dx, t.dy, t.c, t.s, t.f, t.cls});
        const double reach = fmax_ * t_.reach[static_cast<std::size_t>(t.cls) * t_.n + t.cls];
        cand_.add(t.dx, t.dy, reach * reach, {t.c, t.s, t.f, t.cls});
    } else
        gathered_ = -1;
    ++count_[t.cls];
    next_class_ = next_class();
    if (options_.progress && out_.size() % 4096 == 0) options_.progress(out_.size());
}

std::vector<Sample> Sampler::run() {
    // Algorithm 1, lines 7–9: the first sample, uniform in the domain. Only a tile smaller
    // than the proxy rejects it (it meets its own images); up to k tries, since at some
    // angles an elongated proxy may still fit.
    for (int attempt = 0; attempt < options_.k && out_.empty(); ++attempt) {
        Trial first;
        first.cls = next_class_;
        draw_direction(first.cls, first);
        const double x = rng_.uniform(0, repeat_.width), y = rng_.uniform(0, repeat_.height);
        if (place(x, y, first) && !self_conflict(first)) accept(first);
    }
    if (out_.empty())
        throw Error("the tile is too small for the elements of class " + std::to_string(next_class_ + 1) +  // 1-based, as job errors count
                    ": with its spacing, an element would overlap its own copies in the neighbouring tiles");

    std::deque<std::int32_t> active{0};
    Trial t;
    std::int32_t budget_of = -1;
    int budget = 0, fallback = 0;
    const int k = t_.anisotropic ? std::max(1, options_.k * kTrialsAnisotropic / kTrialsPer) : options_.k;
    // Samples around which the wanted class did not fit while the runner-up was held back
    // by the share tolerance: retiring them would leave their gaps empty for good, and such
    // gaps gather where a big class lags (mixed sizes 1:10: holes of several mm beside the
    // big motifs, where the fronts close). They wait here and, once the active list is
    // empty, come back once more with the tolerance lifted, in the order they waited.
    std::vector<std::int32_t> held;
    bool tolerance = true;
    for (;;) {
        if (active.empty()) {
            if (!tolerance || held.empty()) break;
            tolerance = false;
            active.assign(held.begin(), held.end());
            budget_of = -1;  // each gets a fresh budget
        }
        const std::int32_t p = active.front();
        if (p != budget_of) budget_of = p, budget = k, fallback = kFallbackAttempts;
        // The class furthest below its share (eq. 3.8); where it does not fit around p, the
        // runner-up gets a few attempts too, so that gaps too small for one class take another.
        bool found = try_class(p, next_class_, budget, t), held_back = false;
        if (!found && t_.n > 1) {
            const int wanted = next_class_, other = runner_up(wanted);
            held_back = tolerance && (count_[other] + 1) / t_.ratio[other] >
                                         kShareTolerance * (count_[wanted] + 1) / t_.ratio[wanted];
            if (!held_back) found = try_class(p, other, fallback, t);
            if (!found) next_class_ = wanted;
        }
        if (found) {
            active.push_back(static_cast<std::int32_t>(out_.size()));
            accept(t);
        } else {
            active.pop_front();
            if (held_back) held.push_back(p);
        }
    }
    if (options_.progress) options_.progress(out_.size());

    return std::move(out_);
}

}  // namespace

std::vector<Sample> sample(const Repeat& repeat, const std::vector<ClassParams>& classes, Rng& rng,
                           const Options& options) {
    validate(repeat, classes, options);
    double min_area = INFINITY;
    for (const auto& c : classes) min_area = std::min(min_area, kPi * c.a * c.b);
    if (repeat.area() / min_area > static_cast<double>(options.max_samples))
        throw Error("the tile would hold more than " + std::to_string(options.max_samples) +
                    " elements; use bigger elements or a smaller tile");
    std::vector<Sample> out = Sampler(repeat, classes, rng, options).run();
    relax(repeat, classes, out, rng, options.relax_rounds);
    return out;
}

}  // namespace tessera::sampler
