#include "job/coloring_section.hpp"

#include <algorithm>
#include <cairo.h>
#include <cmath>
#include <memory>
#include <set>

#include "coloring/features.hpp"
#include "coloring/overview.hpp"
#include "core/atomic_file.hpp"
#include "core/json.hpp"
#include "core/png.hpp"
#include "job/pdf_page.hpp"
#include "job/profile_key.hpp"
#include "palette/expand.hpp"
#include "print/svg_metadata.hpp"
#include "print/tile_tiff.hpp"
#include "print/tile_vector.hpp"

namespace fs = std::filesystem;

namespace tessera::job {

namespace {

constexpr double kMaxSideMm = 10000;
constexpr double kMaxPixels = 100e6;  // a coloring raster is drawn whole, in memory
constexpr long kMaxSidePx = 32767;    // pixman's limit
constexpr int kMaxTop = 100;
constexpr double kCssPxPerMm = 96 / 25.4;

std::vector<Rgb> parse_palette(TableReader& t) {
    const auto hex = t.strings("palette");
    t.require(hex.has_value() && !hex->empty(), "palette", "is required (a list of \"#RRGGBB\" colours)");
    std::vector<Rgb> palette;
    std::set<std::string> seen;
    for (const std::string& h : *hex) {
        Rgb c;
        t.require(parse_hex(h, c), "palette", "has '" + h + "', expected \"#RRGGBB\"");
        t.require(seen.insert(to_hex(c)).second, "palette", "lists " + to_hex(c) + " twice");
        palette.push_back(c);
    }
    return palette;
}

// The palette must have as many colours as the template has groups, or fewer: then it is
// expanded (run_coloring) to the group count. expand_to, if given, must say that count.
void check_palette_size(TableReader& t, std::size_t colors, std::size_t groups) {
    const std::string has = "has " + std::to_string(colors) + " colours but the template has " + std::to_string(groups) +
                            " colour groups";
    t.require(colors <= groups, "palette", has + ": give at most one colour per group");
    if (const auto to = t.integer("expand_to"))
        t.require(*to == static_cast<std::int64_t>(groups), "expand_to",
                  "must be the template's group count (" + std::to_string(groups) + "): a colouring takes one colour per group");
}

// The palette the colourings use: the given one, expanded to one colour per group if short.
struct UsedPalette {
    std::vector<Rgb> colors;
    bool expanded = false;
    double rating = 0;  // the rating model's rating of an expanded palette
};

UsedPalette used_palette(const ColoringJob& job, const Context& context) {
    if (!job.expansion) return {job.palette};
    palette::Palette p;
    for (const Rgb& c : job.palette) p.push(c);
    Rng rng = context.rng("coloring", job.name);
    const palette::ExpandResult r =
        palette::expand_palette(*job.expansion, p, static_cast<int>(job.tmpl.labels.groups.size()), {}, rng);
    UsedPalette out{{}, true, r.rating};
    for (int i = 0; i < r.palette.size; ++i) out.colors.push_back(r.palette[i]);
    return out;
}

std::size_t assignments_of(std::size_t n) {  // n!, capped
    std::size_t f = 1;
    for (std::size_t i = 2; i <= n && f <= kMaxTop; ++i) f *= i;
    return f;
}

std::vector<Rgb> colors_of(const std::vector<Rgb>& palette, const coloring::Ranking& r) {
    std::vector<Rgb> colors;
    for (const int c : r.color_of_group) colors.push_back(palette[c]);
    return colors;
}

std::vector<std::string> hexes(const std::vector<Rgb>& colors) {
    std::vector<std::string> out;
    for (const Rgb& c : colors) out.push_back(to_hex(c));
    return out;
}

std::string file_of(const ColoringJob& job, std::size_t rank, print::TileFormat f) {
    return job.name + "-" + std::to_string(rank) + print::extension(f);
}

std::string colorings_json(const ColoringJob& job, const UsedPalette& used, const std::vector<coloring::Ranking>& rankings,
                           const print::Provenance& provenance) {
    const auto& groups = job.tmpl.labels.groups;
    JsonWriter w(2);  // one line per top-level key and per coloring
    w.begin_object().key("name").string(job.name).key("template").string(job.template_name).key("groups").begin_array();
    for (const auto& g : groups) w.begin_object().key("id").string(g.id).key("template_color").string(to_hex(g.color)).end_object();
    w.end_array().key("given_palette").strings(hexes(job.palette)).key("palette").strings(hexes(used.colors));
    w.key("expanded").boolean(used.expanded);
    if (used.expanded) w.key("expanded_rating").number(used.rating);
    if (job.print.color == print::ColorSpace::Cmyk) {  // the gamut check of the palette on the profile
        w.key("gamut").begin_object().key("icc").string(job.print.icc.filename().string());
        w.key("max_delta_e").number(print::kGamutDeltaE).key("out_of_gamut").begin_array();
        for (const print::GamutMiss& m : print::out_of_gamut(used.colors, job.print))
            w.begin_object().key("color").string(to_hex(m.color)).key("delta_e").number(m.delta_e).key("nearest").string(to_hex(m.nearest)).end_object();
        w.end_array().end_object();
    }
    w.key("size_mm").numbers({job.width_mm, job.height_mm}).key("dpi").number(job.dpi).key("colorings").begin_array();
    for (std::size_t r = 0; r < rankings.size(); ++r) {
        w.begin_object().key("rank").integer(static_cast<long long>(r + 1)).key("score").number(rankings[r].score);
        w.key("assignment").begin_object();
        for (std::size_t g = 0; g < groups.size(); ++g) w.key(groups[g].id).string(to_hex(used.colors[rankings[r].color_of_group[g]]));
        w.end_object().key("files").begin_array();
        for (const print::TileFormat f : job.formats) w.string(file_of(job, r + 1, f));
        w.end_array().end_object();
    }
    w.end_array().key("overview").string(job.name + "-overview.png");
    return print::provenance_json(w.key("provenance"), provenance).end_object().str() + "\n";
}

void write_coloring(const ColoringJob& job, const std::vector<Rgb>& colors, print::TileFormat f, const fs::path& path,
                    const print::Provenance& provenance) {
    const auto draw = [&](cairo_t* cr) { coloring::draw_coloring(cr, job.tmpl, colors, job.width_mm, job.height_mm); };
    const auto raster = [&] {
        return coloring::render_coloring(job.tmpl, colors, static_cast<int>(job.width_px), static_cast<int>(job.height_px),
                                         job.background);
    };
    switch (f) {
        case print::TileFormat::Pdf:
        case print::TileFormat::Svg: {
            const auto page = [&](cairo_t* cr) {
                if (job.background) {
                    cairo_set_source_rgb(cr, job.background->r, job.background->g, job.background->b);
                    cairo_rectangle(cr, 0, 0, job.width_mm, job.height_mm);
                    cairo_fill(cr);
                }
                draw(cr);
            };
            // An SVG template's SVG output is its own document recoloured: every other byte kept.
            if (f == print::TileFormat::Svg && job.tmpl.svg)
                write_file_atomic(path, print::with_svg_metadata(
                                            coloring::recolor_svg(*job.tmpl.svg, colors,
                                                                  job.sized ? std::optional(std::array<double, 2>{job.width_mm, job.height_mm})
                                                                            : std::nullopt,
                                                                  job.background),
                                            provenance, path.stem().string()));
            else if (f == print::TileFormat::Svg) print::write_svg(path, job.width_mm, job.height_mm, page, provenance);
            else {
                print::PrintSettings print = job.print;
                print.provenance = provenance;
                print::write_pdf(path, job.width_mm, job.height_mm, page, print);
            }
            break;
        }
        case print::TileFormat::Png:
            write_png(path, raster(), PngOptions{job.dpi, provenance.fields(), {}});
            break;
        case print::TileFormat::Tiff: {
            const Image im = raster();
            print::Raster r;
            r.width = im.width;
            r.height = im.height;
            r.channels = im.channels;
            r.dpi = job.dpi;
            r.fill = [&im](long y0, long rows, std::uint8_t* out) {
                std::copy_n(im.at(0, static_cast<int>(y0)), static_cast<std::size_t>(rows) * im.width * im.channels, out);
            };
            std::optional<print::CmykTransform> cmyk;
            if (job.print.color == print::ColorSpace::Cmyk) cmyk.emplace(job.print);
            print::write_tiff(path, r, {cmyk ? &*cmyk : nullptr, provenance.text()});
            break;
        }
    }
}

}  // namespace

ColoringJob parse_coloring(TableReader& t, const std::string& name) {
    ColoringJob job;
    job.name = name;
    const auto template_file = t.input_file("template");
    t.require(template_file.has_value(), "template", "is required (an SVG or PNG template)");
    std::vector<Rgb> palette = parse_palette(t);
    const auto top = t.integer("top").value_or(1);
    t.require(top >= 1 && top <= kMaxTop, "top", "must be a whole number from 1 to 100");
    const auto profile_name = t.string("profile");
    std::optional<print::OutputProfile> profile;
    if (profile_name) profile = load_profile(t, *profile_name);
    job.print = section_print_settings(t, profile, false);
    using print::TileFormat;
    job.formats = job.print.formats.value_or(std::vector<TileFormat>{TileFormat::Pdf, TileFormat::Svg, TileFormat::Png});
    t.require(!job.formats.empty(), "formats", "is empty");
    const auto size = t.numbers("size_mm", 2);
    const auto dpi = t.number("dpi");
    // Transparent by default, unlike tiles: a template covers its canvas itself, and an SVG
    // template's SVG output stays its own document.
    if (t.has("background") && t.string("background") != std::string("transparent")) job.background = t.colour("background");
    if (t.has("expand_to")) t.integer("expand_to");  // read here, checked against the template below
    const auto model_file = t.input_file("model");
    t.finish();

    job.dpi = dpi.value_or(profile ? profile->dpi : 300.0);
    t.require(job.dpi >= 10 && job.dpi <= 4800, "dpi", "must be between 10 and 4800");

    try {
        job.tmpl = coloring::load_colorable_template(*template_file);
    } catch (const Error& e) {  // keep the template's own position, else point at the key
        if (!e.pos().file.empty() && e.pos().line > 0) throw;
        throw Error("template " + template_file->filename().string() + ": " + e.message(), t.pos("template"));
    }
    job.template_name = template_file->filename().string();
    const std::size_t groups = job.tmpl.labels.groups.size();
    check_palette_size(t, palette.size(), groups);
    job.palette = std::move(palette);
    if (job.palette.size() < groups)
        job.expansion = std::make_shared<const palette::Model>(palette::load_model(palette::default_model_path()));

    // The drawn size: size_mm, else the template's own (an SVG's width and height, a PNG's
    // pixels at the section's dpi, so that its raster outputs are pixel for pixel).
    if (size) {
        t.require((*size)[0] > 0 && (*size)[1] > 0 && (*size)[0] <= kMaxSideMm && (*size)[1] <= kMaxSideMm, "size_mm",
                  "must be positive and at most 10000 mm a side");
        job.width_mm = (*size)[0];
        job.height_mm = (*size)[1];
        job.sized = true;
    } else if (job.tmpl.svg) {
        job.width_mm = job.tmpl.svg->width / kCssPxPerMm;
        job.height_mm = job.tmpl.svg->height / kCssPxPerMm;
    } else {
        job.width_mm = job.tmpl.labels.map.width / job.dpi * 25.4;
        job.height_mm = job.tmpl.labels.map.height / job.dpi * 25.4;
    }
    if (profile) {
        const double printable_mm = profile->printable_width_mm();
        t.require(job.width_mm <= printable_mm + 1e-9, size ? "size_mm" : "profile",
                  "makes the colouring wider than the " + std::to_string(static_cast<int>(printable_mm)) +
                      " mm that profile '" + profile->name + "' prints across");
    }
    job.width_px = std::max(1L, std::lround(job.width_mm / 25.4 * job.dpi));
    job.height_px = std::max(1L, std::lround(job.height_mm / 25.4 * job.dpi));
    const bool raster = std::any_of(job.formats.begin(), job.formats.end(), [](print::TileFormat f) {
        return f == print::TileFormat::Png || f == print::TileFormat::Tiff;
    });
    t.require(!raster || (job.width_px <= kMaxSidePx && job.height_px <= kMaxSidePx &&
                          double(job.width_px) * job.height_px <= kMaxPixels),
              dpi ? "dpi" : size ? "size_mm" : "template",
              "gives a raster of " + std::to_string(job.width_px) + "x" + std::to_string(job.height_px) +
                  " pixels, more than a colouring may have (100 megapixels, 32767 a side): lower dpi or size");
    require_pdf_page(t, size ? "size_mm" : "template", job.width_mm, job.height_mm, job.formats);

    job.ranker = coloring::load_ranker_model(model_file.value_or(coloring::default_ranker_model_path()));
    job.features = coloring::compute_features(job.tmpl.labels.map, static_cast<int>(groups));
    job.count = std::min<std::size_t>(static_cast<std::size_t>(top), assignments_of(groups));
    return job;
}

void run_coloring(const ColoringJob& job, const Context& context) {
    const UsedPalette used = used_palette(job, context);
    const std::vector<coloring::Ranking> rankings = coloring::rank_assignments(job.features, used.colors, job.ranker, job.count);
    std::vector<coloring::ShownColoring> shown;
    for (std::size_t r = 0; r < rankings.size(); ++r) {
        const std::vector<Rgb> colors = colors_of(used.colors, rankings[r]);
        for (const print::TileFormat f : job.formats) write_coloring(job, colors, f, context.output(file_of(job, r + 1, f), ""), context.provenance);
        shown.push_back({static_cast<int>(r + 1), rankings[r].score, colors});
    }
    write_png(context.output(job.name, "-overview.png"), coloring::coloring_overview(job.tmpl, shown),
              PngOptions{0, context.provenance.fields(), {}});
    write_file_atomic(context.output(job.name, ".colorings.json"), colorings_json(job, used, rankings, context.provenance));
}

Estimate estimate_coloring(const ColoringJob& job) {
    // A raster is drawn whole (Cairo's ARGB and the output image: 8 bytes a pixel), about 20 ns a
    // pixel; a vector page records the template (8 bytes of Cairo state per byte of SVG, as for
    // tile elements) at about 1 us a byte.
    const double pixels = double(job.width_px) * double(job.height_px);
    const double svg_bytes = job.tmpl.svg ? double(job.tmpl.svg->svg.size()) : pixels * 4;
    Estimate e;
    double drawing = 0;
    for (const print::TileFormat f : job.formats) {
        const bool raster = f == print::TileFormat::Png || f == print::TileFormat::Tiff;
        drawing = std::max(drawing, raster ? pixels * 8 : svg_bytes * 8);
        e.seconds += double(job.count) * (raster ? pixels * 20e-9 : svg_bytes * 1e-6);
        e.output += double(job.count) * (raster ? pixels * (f == print::TileFormat::Tiff ? 4 : 1.5) : svg_bytes);
    }
    e.memory = kBaseMemory + drawing;
    return e;
}

std::vector<std::string> coloring_outputs(const ColoringJob& job) {
    std::vector<std::string> names;
    for (std::size_t r = 0; r < job.count; ++r)
        for (const print::TileFormat f : job.formats) names.push_back(file_of(job, r + 1, f));
    names.push_back(job.name + "-overview.png");
    names.push_back(job.name + ".colorings.json");
    return names;
}

Section coloring_section(TableReader& table, const std::string& name) {
    auto job = std::make_shared<const ColoringJob>(parse_coloring(table, name));
    return {coloring_outputs(*job), [job](const Context& context) { run_coloring(*job, context); }, estimate_coloring(*job)};
}

}  // namespace tessera::job
