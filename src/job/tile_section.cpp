#include "job/tile_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>

#include "core/atomic_file.hpp"
#include "core/json.hpp"
#include "core/png.hpp"
#include "job/pdf_page.hpp"
#include "job/profile_key.hpp"
#include "print/sheet.hpp"
#include "print/tile.hpp"
#include "print/flow_png.hpp"
#include "sampler/samples_csv.hpp"

namespace tessera::job {

namespace {

constexpr double kMaxSideMm = 10000;          // 10 m: beyond any print shop's roll
constexpr double kMaxRasterPixels = 600e6;    // ~2.4 GB RGBA
constexpr double kMaxSamples = 5e6;
// spread = "relaxed": 8 rounds lift one class of circles from rho 0.79 to 0.90 (4: 0.87;
// bench_quality_bench).
constexpr int kRelaxRounds = 8;

// An element loaded and its proxy fitted once per process: a batch of jobs naming one element
// would otherwise validate it with librsvg and fit its proxy (most of a re-run's time) per job.
// Keyed by the file's identity and state, so a file changed between jobs is loaded again.
std::pair<print::Element, print::Proxy> fitted_element(const std::filesystem::path& file, double size, print::ProxyKind kind) {
    namespace fs = std::filesystem;
    std::error_code e1, e2, e3;  // any failure: no caching, load_svg reports it
    const auto key = std::make_tuple(fs::weakly_canonical(file, e1).string(), fs::last_write_time(file, e2).time_since_epoch().count(),
                                     fs::file_size(file, e3), size, kind);
    const bool cacheable = !e1 && !e2 && !e3;
    static std::mutex mutex;
    static std::map<decltype(key), std::pair<print::Element, print::Proxy>> cache;
    {
        const std::lock_guard<std::mutex> lock(mutex);
        if (const auto it = cache.find(key); cacheable && it != cache.end()) {
            auto hit = it->second;
            hit.first.source = file;  // errors name the file as this job spells it
            return hit;
        }
    }
    print::Element element = load_svg(file);
    const print::Proxy fitted = print::fit_proxy(element, size, kind);
    const std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() >= 1024) cache.clear();  // bounded for long-lived callers (the in-memory fuzzer)
    if (cacheable) cache.emplace(key, std::make_pair(element, fitted));
    return {element, fitted};
}

// fill_spacing: the tile's spacing factor for its fill (1 / sqrt(fill)).
void parse_class(TableReader& c, TileJob& tile, double fill_spacing) {
    const auto element_file = c.input_file("element");
    c.require(element_file.has_value(), "element", "is required (an SVG file)");
    const double ratio = c.number("ratio").value_or(1.0);
    c.require(ratio > 0, "ratio", "must be positive");
    const auto size = c.number("size_mm");
    c.require(size.has_value(), "size_mm", "is required (the element's longer side in mm)");
    c.require(*size > 0 && *size <= kMaxSideMm, "size_mm", "must be positive and at most 10000 mm");
    const double spacing = c.number("spacing").value_or(1.0);
    c.require(spacing >= 1 && spacing <= 10, "spacing", "must be between 1 (proxies may touch) and 10");
    const double proxy_scale = c.number("proxy_scale").value_or(1.0);
    c.require(proxy_scale >= 0.1 && proxy_scale <= 4, "proxy_scale",
              "must be between 0.1 and 4 (< 1 lets elements overlap, > 1 keeps air around them)");
    const auto proxy = c.choice("proxy", print::kProxyKindNames).value_or(print::ProxyKind::Auto);
    using sampler::Orientation;
    const auto orientation = c.choice("orientation", sampler::kOrientationNames).value_or(Orientation::Fixed);
    c.require(orientation != Orientation::Flow || !tile.strokes.empty(), "orientation",
              "= 'flow' needs a [tile.flow] table with strokes");
    const double angle = c.number("angle_deg").value_or(0.0);
    const auto range = c.number("range_deg");
    c.require(orientation == Orientation::Range || !range, "range_deg", "only applies to orientation = 'range'");
    c.require(orientation != Orientation::Range || range, "range_deg", "is required for orientation = 'range'");
    c.require(!range || (*range >= 0 && *range <= 360), "range_deg", "must be between 0 and 360");
    c.require(orientation != Orientation::Random || !c.has("angle_deg"), "angle_deg",
              "does not apply to orientation = 'random'");
    c.finish();

    print::Element element;
    print::Proxy fitted;
    try {
        std::tie(element, fitted) = fitted_element(*element_file, *size, proxy);
    } catch (const Error& e) {  // report it where the job names the file
        throw Error(c.path() + ": element: " + e.message(), c.pos("element"));
    }
    tile.classes.push_back({element, *size, fitted});

    sampler::ClassParams p;
    // §3.1: the proxy the sampler keeps apart, scaled; the element is drawn at its own size.
    p.a = fitted.a * proxy_scale;
    p.b = fitted.b * proxy_scale;
    p.ratio = ratio;
    p.spacing = spacing * fill_spacing;
    p.orientation = orientation;
    // The sampler orients proxies; the element's own angle is the proxy's minus its offset.
    p.angle_deg = angle + fitted.angle_offset_rad * 180.0 / M_PI;
    p.range_deg = range.value_or(0.0);
    tile.params.push_back(p);
}

// [tile.flow]: strokes = [[[x, y], ...], ...] in tile mm, decay (kappa of eq. 3.10, 1 / mm^2;
// by default a stroke's pull halves within about a tenth of the tile's shorter side), flow_png.
void parse_flow(TableReader& f, TileJob& tile) {
    const auto strokes = f.polylines("strokes");
    f.require(strokes && !strokes->empty(), "strokes", "is required: one or more polylines [[x, y], ...] in mm");
    for (const auto& s : *strokes) {
        sampler::FlowStroke stroke;
        for (const auto& p : s.points) stroke.points.push_back({p[0], p[1]});
        bool distinct = false;
        for (const auto& p : stroke.points) distinct |= p.x != stroke.points[0].x || p.y != stroke.points[0].y;
        if (!distinct) throw Error(f.path() + ": 'strokes': a stroke needs at least two distinct points", s.pos);
        tile.strokes.push_back(std::move(stroke));
    }
    const double side = std::min(tile.spec.width_mm, tile.spec.height_mm);
    const double fallback = std::log(2.0) / ((0.1 * side) * (0.1 * side));
    tile.decay = f.number("decay").value_or(fallback);
    f.require(tile.decay > 0 && std::isfinite(tile.decay), "decay", "must be positive (1 / mm^2)");
    tile.flow_png = f.boolean("flow_png").value_or(false);
    f.finish();
}

// [tile.density]: map = "map.png" (grey, stretched over the tile, wrapping; black densest),
// range = [densest, sparsest] spacing factors (default [1, 3]), class = k (default: every
// class of the `classes` the tile has). Returns the class, if one is named.
std::optional<std::int64_t> parse_density(TableReader& d, TileJob& tile, std::size_t classes) {
    const auto file = d.input_file("map");
    d.require(file.has_value(), "map", "is required (a grey PNG)");
    const auto range = d.numbers("range", 2).value_or(std::vector<double>{1, 3});
    d.require(range[0] >= 0.5 && range[1] >= range[0] && range[1] <= 10, "range",
              "must be [densest, sparsest] spacing factors with 0.5 <= densest <= sparsest <= 10");
    const auto cls = d.integer("class");
    d.require(!cls || *cls >= 0, "class", "must be a class index from 0");
    d.require(!cls || !classes || *cls < static_cast<std::int64_t>(classes), "class", "names no [[tile.class]] (0-based)");
    d.finish();
    const Image img = read_png(*file, d.pos("map"));
    std::vector<float> grey(static_cast<std::size_t>(img.width) * img.height);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            // Luminance of the sRGB values (a grey map has r = g = b).
            const double l = img.channels >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : p[0];
            grey[static_cast<std::size_t>(y) * img.width + x] = static_cast<float>(l / 255);
        }
    tile.density = std::make_shared<sampler::DensityMap>(img.width, img.height, std::move(grey), range[0], range[1],
                                                        tile.spec.width_mm, tile.spec.height_mm);
    return cls;
}

}  // namespace

TileJob parse_tile(TableReader& t, const std::string& name) {
    TileJob tile;
    tile.name = name;
    tile.pos = t.pos();
    const auto size_mm = t.numbers("size_mm", 2);
    const auto size_in = t.numbers("size_in", 2);
    t.require(size_mm || size_in, "size_mm", "is required (or size_in): the tile's [width, height]");
    t.require(!(size_mm && size_in), "size_in", "conflicts with size_mm: give one of them");
    std::vector<double> size = size_mm ? *size_mm : *size_in;
    if (size_in) size = {size[0] * 25.4, size[1] * 25.4};
    const std::string size_key = size_mm ? "size_mm" : "size_in";
    t.require(size[0] > 0 && size[1] > 0, size_key, "must be positive");
    t.require(size[0] <= kMaxSideMm && size[1] <= kMaxSideMm, size_key, "is too large (at most 10000 mm a side)");
    tile.spec.width_mm = size[0];
    tile.spec.height_mm = size[1];

    const auto profile_name = t.string("profile");
    std::optional<print::OutputProfile> profile;
    if (profile_name) {
        profile = load_profile(t, *profile_name);
        const double printable_mm = profile->printable_width_mm();
        t.require(size[0] <= printable_mm + 1e-9, size_key,
                  "makes the tile wider than the " + std::to_string(static_cast<int>(printable_mm)) +
                      " mm that profile '" + profile->name + "' prints across");
    }
    const double dpi = t.number("dpi").value_or(profile ? profile->dpi : 300.0);
    t.require(dpi >= 10 && dpi <= 4800, "dpi", "must be between 10 and 4800");
    tile.spec.dpi = dpi;
    std::vector<std::string> kinds;
    for (const auto& k : sampler::repeat_kinds()) kinds.push_back(k.name);
    tile.spec.repeat.kind = t.choice("repeat", kinds).value_or("straight");
    const sampler::RepeatKind& kind = *sampler::find_repeat_kind(tile.spec.repeat.kind);
    const auto fraction = t.fraction("drop_fraction");
    t.require(!fraction || kind.takes_fraction, "drop_fraction", "only applies to repeat = 'drop' or 'brick'");
    t.require(!fraction || (*fraction > 0 && *fraction < 1), "drop_fraction", "must lie strictly between 0 and 1");
    tile.spec.repeat.fraction = fraction.value_or(0.0);
    const auto clip = t.choice("clip", {"cut", "inside"});
    t.require(!clip || !kind.periodic, "clip", "only applies to a bounded layout (repeat = 'none' or 'center')");
    tile.spec.repeat.clip = clip == std::string("inside") ? sampler::Clip::Inside : sampler::Clip::Cut;

    using print::TileFormat;
    tile.print = section_print_settings(t, profile, true);
    if (tile.print.sheet && t.has("sheet"))  // a profile's sheet is checked above
        t.require(tile.print.sheet->width_mm >= size[0] - 1e-9, "sheet",
                  "is " + json_number(tile.print.sheet->width_mm) + " mm wide, narrower than one tile (" +
                      json_number(size[0]) + " mm)");
    t.require(!tile.print.sheet || print::sheet_shift(tile.spec, 1, 1), "repeat",
              "= '" + tile.spec.repeat.kind + "' cannot be stepped over a sheet (straight, half-drop, half-brick, drop, brick can)");
    tile.formats = tile.print.formats.value_or(std::vector<TileFormat>{TileFormat::Pdf, TileFormat::Svg, TileFormat::Png});
    tile.export_samples = t.boolean("export_samples").value_or(false);
    // formats = [] with export_samples: a layout-only run (just the samples CSV).
    t.require(!tile.formats.empty() || tile.export_samples, "formats",
              "is empty (a layout-only run needs export_samples = true)");
    require_pdf_page(t, size_key, size[0], size[1], tile.formats);
    bool raster = false;
    for (const TileFormat f : tile.formats) raster |= f == TileFormat::Png || f == TileFormat::Tiff;
    const double pixels = (size[0] / 25.4 * dpi) * (size[1] / 25.4 * dpi);
    t.require(!raster || pixels <= kMaxRasterPixels, "dpi",
              "gives a raster of " + std::to_string(static_cast<long long>(pixels / 1e6)) +
                  " megapixels, more than the 600 a tile may have: lower dpi or size");

    if (t.has("background") && t.string("background") == std::string("transparent")) {
        tile.spec.background.reset();
    } else {
        tile.spec.background = t.colour("background").value_or(Rgb{1, 1, 1});
    }
    if (auto flow = t.table("flow")) parse_flow(*flow, tile);
    auto classes = t.tables("class");
    std::optional<std::int64_t> density_class;
    if (auto density = t.table("density")) density_class = parse_density(*density, tile, classes.size());

    // fill < 1: fewer elements, as evenly spread: every exclusion zone grows by 1 / sqrt(fill),
    // so about fill times the maximal count fits.
    const double fill = t.number("fill").value_or(1.0);
    t.require(fill >= 0.01 && fill <= 1, "fill", "must be between 0.01 and 1 (1: as full as the spacing allows)");
    const auto spread = t.choice("spread", {"poisson", "relaxed"}).value_or("poisson");
    if (spread == "relaxed") tile.relax_rounds = kRelaxRounds;
    t.require(!classes.empty(), "class", "is missing: a tile needs at least one [[tile.class]]");
    t.finish();
    for (auto& c : classes) parse_class(c, tile, 1 / std::sqrt(fill));
    if (tile.density) {
        for (std::size_t i = 0; i < tile.params.size(); ++i)
            tile.params[i].follows_density = !density_class || static_cast<std::int64_t>(i) == *density_class;
    }
    for (const auto& p : tile.params)
        t.require(!tile.relax_rounds || (p.orientation != sampler::Orientation::Flow && !p.follows_density), "spread",
                  "'relaxed' does not apply to flow or density classes (their spacing depends on the position)");

    double expected = 0;  // samples if proxies packed the tile: a cheap bound on the work asked for
    for (const auto& p : tile.params) expected = std::max(expected, size[0] * size[1] / (M_PI * p.a * p.b));
    char about[32];  // beyond long long for absurd sizes such as size_mm = 1e-9
    std::snprintf(about, sizeof about, expected < 1e12 ? "%.0f" : "%.3g", expected);
    t.require(expected <= kMaxSamples, "class", std::string("elements are too small for the tile: about ") + about +
                                                    " would be placed (limit 5 million)");
    return tile;
}

void run_tile(const TileJob& tile, const Context& context) {
    Rng rng = context.rng("tile", tile.name);
    const sampler::Repeat repeat = sampler::make_repeat(tile.spec.repeat, tile.spec.width_mm, tile.spec.height_mm);
    sampler::Options options;
    options.density = tile.density.get();
    options.relax_rounds = tile.relax_rounds;
    std::optional<sampler::FlowField> flow;
    if (!tile.strokes.empty()) {
        flow.emplace(tile.strokes, tile.decay, repeat);
        options.flow = &*flow;
    }
    if (context.progress)
        options.progress = [&](std::size_t n) { std::cerr << "\r" << tile.name << ": " << n << " elements placed" << std::flush; };
    std::vector<sampler::Sample> samples;
    try {
        samples = sampler::sample(repeat, tile.params, rng, options);
    } catch (const Error& e) {  // e.g. an element too big for its tile: point at the tile
        throw Error("tile '" + tile.name + "': " + e.message(), tile.pos);
    }
    if (context.progress) std::cerr << "\n";

    std::vector<print::Placement> placements;
    placements.reserve(samples.size());
    for (const auto& s : samples) placements.push_back({s.p.x, s.p.y, s.angle_rad, s.cls});
    print::PrintSettings print = tile.print;
    print.provenance = context.provenance;
    print::write_tile(tile.spec, tile.classes, placements, context.output(tile.name, ""), tile.formats, print);
    if (tile.flow_png) print::write_flow_png(context.output(tile.name, "-flow.png"), *flow, tile.strokes, print.provenance);
    if (!tile.formats.empty()) print::write_preview(tile.spec, tile.classes, placements, context.output(tile.name, "-preview.png"), print.provenance);
    if (tile.export_samples) write_file_atomic(context.output(tile.name, ".samples.csv"), sampler::format_samples_csv(sampler::with_proxies(samples, tile.params), &repeat));
}

Estimate estimate_tile(const TileJob& tile) {
    // Times and outputs measured with /usr/bin/time on a 200 x 200 mm tile of 1,268 5 KB
    // elements and a 2 x 2 m layout of 127,749 samples: per element and byte of its SVG, what
    // Cairo's vector surfaces write (PDF 0.45 compressed, SVG 2.4) and the time a draw takes
    // (PDF 0.7 us, SVG 0.45 us, raster 0.11 us).
    // Memory measured by bench/estimate_bench.cpp (`build/bench_estimate_bench tile`, 2026-12-22,
    // the project's 2-core machine at load 8; peak resident set of `tessera run` against the
    // estimate), garden elements at spacing 1: the sampler places 0.42 of the packing bound
    // (33 k to 534 k samples, so kPlacedFraction 0.5), and a placed sample costs 297 bytes
    // through a layout-only run (the sampler's 37, the samples with their proxies, the CSV text:
    // 75 -> 189 MiB from 133 k to 534 k samples). Per placed element drawn and byte of its SVG,
    // Cairo's PDF surface holds 1.5 until the file is finished (2.5 here), its SVG surface 8
    // (not re-measured: both record the whole page); a raster holds 1.5 times its 4 bytes a
    // pixel (the surface and its PNG), and so does the 3 x 3 preview (print/tile.hpp). The
    // estimate is then 1.1 to 1.45 times the peak over the bench's tiles.
    constexpr double kPlacedFraction = 0.5, kSampleBytes = 300, kSampleSeconds = 25e-6;
    constexpr double kPdfHeld = 2.5, kSvgHeld = 8, kRasterHeld = 4 * 1.5;
    constexpr double kPixelSeconds = 20e-9, kRasterBytesPerPixel = 1.5;
    constexpr double kBandBytes = 96.0 * (1 << 20);  // a band and its chunk (print/tile_raster.hpp)
    const double w = tile.spec.width_mm, h = tile.spec.height_mm;
    double n = 0, ratios = 0, element_bytes = 0, size = 0;
    for (std::size_t i = 0; i < tile.params.size(); ++i) {
        const auto& p = tile.params[i];
        n = std::max(n, w * h / (M_PI * p.a * p.b));  // proxies packing the tile: an upper bound
        ratios += p.ratio;
        element_bytes += p.ratio * static_cast<double>(tile.classes[i].element.bytes->size());
        size = std::max(size, tile.classes[i].size_mm);
    }
    element_bytes /= ratios;
    // Elements crossing the border are drawn again at their images (up to four times).
    const double drawn = n * std::min(4.0, 1 + 4 * size * (w + h) / (w * h));
    const double pixels = (w / 25.4 * tile.spec.dpi) * (h / 25.4 * tile.spec.dpi);
    const double placed = kPlacedFraction * n;
    Estimate e;
    e.seconds = n * kSampleSeconds;
    // The largest format's own memory (formats, then the preview, are written one after another).
    double drawing = tile.formats.empty() ? 0 : print::kPreviewPixels * print::kPreviewPixels * kRasterHeld;
    for (const print::TileFormat f : tile.formats) {
        using print::TileFormat;
        const bool vector = f == TileFormat::Pdf || f == TileFormat::Svg;
        const double drawn_bytes = drawn * element_bytes;
        if (vector) {
            drawing = std::max(drawing, kPlacedFraction * drawn_bytes * (f == TileFormat::Pdf ? kPdfHeld : kSvgHeld));
            e.output += drawn_bytes * (f == TileFormat::Pdf ? 0.45 : 2.4);
            e.seconds += drawn_bytes * (f == TileFormat::Pdf ? 0.7e-6 : 0.45e-6);
        } else {
            drawing = std::max(drawing, std::min(pixels * kRasterHeld, kBandBytes));
            e.output += pixels * (f == TileFormat::Tiff ? 4 : kRasterBytesPerPixel);
            e.seconds += drawn_bytes * 0.11e-6 + pixels * kPixelSeconds;
        }
    }
    if (!tile.formats.empty()) e.seconds += 9 * drawn * element_bytes * 0.11e-6;  // the 3 x 3 preview
    if (tile.print.sheet) drawing += pixels * 4 * 2;  // the tile's raster, whole, stepped over the sheet
    e.memory = kBaseMemory + placed * kSampleBytes + drawing;
    if (tile.export_samples) e.output += n * 80;
    return e;
}

std::vector<std::string> tile_outputs(const TileJob& tile) {
    std::vector<std::string> names;
    for (const auto f : tile.formats) names.push_back(tile.name + print::extension(f));
    if (!tile.formats.empty()) names.push_back(tile.name + "-preview.png");
    if (tile.flow_png) names.push_back(tile.name + "-flow.png");
    if (tile.export_samples) names.push_back(tile.name + ".samples.csv");
    for (const auto& f : print::sheet_outputs(tile.print, tile.formats)) names.push_back(tile.name + f);
    return names;
}

Section tile_section(TableReader& table, const std::string& name) {
    auto tile = std::make_shared<const TileJob>(parse_tile(table, name));
    return {tile_outputs(*tile), [tile](const Context& context) { run_tile(*tile, context); }, estimate_tile(*tile)};
}

}  // namespace tessera::job
