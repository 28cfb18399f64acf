// `tessera analyze SAMPLES.csv… [--size W,H] [--repeat KIND] [--warp auto|SX,SY] [--out DIR]
// [--json]`: spectral and spacing analysis of samples CSVs (per run: counts per class,
// spacing, rho, coverage, proxy overlaps on the repeat's lattice, low-frequency energy; over
// all runs: the averaged radial power spectrum and anisotropy of the union and of each
// class; optionally their plots and periodogram images). The tile and repeat come from the
// flags, else from each CSV's leading "# repeat=..." comment, else the points' bounding
// box; the runs must agree on them.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>
#include <utility>

#include "cli/options.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json.hpp"
#include "job/manifest.hpp"
#include "print/provenance.hpp"
#include "print/spectrum_plot.hpp"
#include "sampler/analysis.hpp"
#include "sampler/run_spectra.hpp"
#include "sampler/samples_csv.hpp"
#include "sampler/warp.hpp"

namespace tessera::cli {
namespace {

namespace fs = std::filesystem;
using sampler::Analysis;
using sampler::SetSpectrum;
using sampler::SetStats;

// The periodograms' largest frequency, in cycles across the period: the low-frequency ratio
// (below half the density frequency) stays exact to about 2.9 M points in a square tile, the
// averaged spectra reach the principal frequency to about 260 k (memory and time grow with the
// square of these).
constexpr int kAnalysisHalf = 1024, kSpectraHalf = 512;
constexpr double kMaxSideMm = 1e6;  // 1 km: far beyond any print, and areas stay finite

// "W,H" in mm, both positive and at most kMaxSideMm.
std::pair<double, double> parse_size(const std::string& text) {
    double w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf%c", &w, &h, &tail) != 2 || !(w > 0) || !(h > 0) || !std::isfinite(w) ||
        !std::isfinite(h))
        throw Error("--size must be W,H: the tile's width and height in mm, both positive (got '" + text + "')");
    if (w > kMaxSideMm || h > kMaxSideMm)
        throw Error("--size " + text + " is too large: at most 1000000 mm (1 km) a side");
    return {w, h};
}

// "KIND" or "KIND:F" (drop / brick with their drop_fraction).
sampler::RepeatParams parse_repeat_flag(const std::string& text) {
    sampler::RepeatParams p;
    const std::size_t colon = text.find(':');
    p.kind = text.substr(0, colon);
    if (!sampler::find_repeat_kind(p.kind))
        throw Error("--repeat '" + p.kind + "' is not one of " + sampler::repeat_kind_names());
    if (colon != std::string::npos) {
        char* end = nullptr;
        const std::string f = text.substr(colon + 1);
        p.fraction = std::strtod(f.c_str(), &end);
        if (f.empty() || *end || !sampler::find_repeat_kind(p.kind)->takes_fraction || !(p.fraction > 0 && p.fraction < 1))
            throw Error("--repeat " + text + ": only drop and brick take a fraction, strictly between 0 and 1 (drop:0.25)");
    }
    return p;
}

// Without --size: the points' bounding box, moved to the origin, analysed without wrap.
sampler::Repeat bounding_box(std::vector<sampler::ProxySample>& samples, const std::string& file) {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const auto& s : samples)
        x0 = std::min(x0, s.p.x), y0 = std::min(y0, s.p.y), x1 = std::max(x1, s.p.x), y1 = std::max(y1, s.p.y);
    if (!(x1 > x0) || !(y1 > y0)) throw Error("the points' bounding box is empty: give the tile with --size W,H", {file});
    for (auto& s : samples) s.p.x -= x0, s.p.y -= y0;
    return sampler::bounded_repeat(x1 - x0, y1 - y0);
}

// "auto" (from the proxies) or "SX,SY": the scaling that warps the set back (warp.hpp).
std::optional<sampler::Warp> parse_warp(const std::string& text) {
    if (text == "auto") return std::nullopt;
    sampler::Warp w;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf%c", &w.sx, &w.sy, &tail) != 2 || !(w.sx > 0) || !(w.sy > 0) ||
        !(w.sx <= 1e6) || !(w.sy <= 1e6) || !(w.sx >= 1e-6) || !(w.sy >= 1e-6))
        throw Error("--warp must be auto or SX,SY: the scale factors along x and y, each from 1e-6 to 1e6 (got '" + text + "')");
    return w;
}

// One samples CSV, its tile and repeat resolved.
struct Run {
    std::string file;
    std::vector<sampler::ProxySample> samples;
    sampler::Repeat repeat;
    int repeat_line = 0;  // 1 when the repeat came from the CSV's comment line
};

Run read_run(const std::string& file, const po::variables_map& vm, const std::string& size, const std::string& repeat) {
    Run run{file, {}, {}, 0};
    std::vector<int> lines;
    std::optional<sampler::Repeat> from_csv;
    run.samples = sampler::read_samples_csv(file, &lines, &from_csv);
    if (vm.count("size") || vm.count("repeat")) {
        if (!vm.count("size") && !from_csv) throw Error("--repeat needs --size W,H (the CSV names no tile)", {file});
        const auto [w, h] = vm.count("size") ? parse_size(size) : std::pair{from_csv->width, from_csv->height};
        sampler::RepeatParams params;
        if (vm.count("repeat")) params = parse_repeat_flag(repeat);
        else if (from_csv) params = {from_csv->kind, from_csv->fraction, from_csv->clip};
        run.repeat = sampler::make_repeat(params, w, h);
    } else if (from_csv) {
        run.repeat = *from_csv, run.repeat_line = 1;
    } else {
        run.repeat = bounding_box(run.samples, file);
    }
    // --size is checked as it is parsed; the comment's size and the bounding box here.
    if (!(run.repeat.width <= kMaxSideMm) || !(run.repeat.height <= kMaxSideMm))
        throw Error("the tile (" + json_number(run.repeat.width) + " x " + json_number(run.repeat.height) +
                        " mm) is too large: at most 1000000 mm (1 km) a side",
                    {file, run.repeat_line, run.repeat_line});
    for (std::size_t i = 0; i < run.samples.size(); ++i) {
        const auto& p = run.samples[i].p;
        if (p.x < 0 || p.y < 0 || p.x > run.repeat.width || p.y > run.repeat.height)
            throw Error("the sample at (" + json_number(p.x) + ", " + json_number(p.y) + ") lies outside the " +
                            json_number(run.repeat.width) + " x " + json_number(run.repeat.height) + " mm tile",
                        {file, lines[i]});
    }
    return run;
}

// Spectra are averaged over runs of one tile: every run must have the first one's repeat.
void check_same_tile(const std::vector<Run>& runs) {
    const std::string first = sampler::describe_repeat(runs[0].repeat);
    for (const Run& r : runs)
        if (sampler::describe_repeat(r.repeat) != first)
            throw Error("the tile '" + sampler::describe_repeat(r.repeat) + "' differs from '" + first + "' of " +
                            runs[0].file + ": runs analysed together must share the repeat and tile size",
                        {r.file, r.repeat_line, r.repeat_line});
}

// The pictures of one set: its periodogram and its radial plot (empty when it has none).
struct Figures {
    std::string name;  // "all", "class 0", ...
    std::filesystem::path spectrum_png, radial_png;
    std::string spectrum_bytes, radial_bytes;
};

std::vector<Figures> make_figures(const std::string& out_dir, const std::string& stem, const sampler::RunSpectra& sp) {
    std::vector<Figures> out;
    for (std::size_t i = 0; i <= sp.classes.size(); ++i) {
        const SetSpectrum& s = i ? sp.classes[i - 1] : sp.all;
        Figures f;
        f.name = i ? "class " + std::to_string(i - 1) : "all";
        if (s.runs && !s.radial.freq.empty()) {
            const std::string base = stem + (i ? ".class" + std::to_string(i - 1) : "");
            f.spectrum_png = fs::path(out_dir) / (base + ".spectrum.png");
            f.radial_png = fs::path(out_dir) / (base + ".radial.png");
            f.spectrum_bytes = sampler::spectrum_png(s.spectrum);
            char title[128];
            std::snprintf(title, sizeof title, "%s, MEAN OF %zu RUN%s", i ? f.name.c_str() : "ALL SAMPLES", s.runs,
                          s.runs == 1 ? "" : "S");
            f.radial_bytes = print::radial_plot_png(s, title);
        }
        out.push_back(std::move(f));
    }
    return out;
}

void path_or_null(JsonWriter& w, const char* key, const fs::path& p) {
    w.key(key);
    if (p.empty()) w.null();
    else w.string(p.string());
}

void stats_json(JsonWriter& w, const SetStats& s) {
    w.key("count").integer(static_cast<long long>(s.count)).key("rho").number(s.rho).key("coverage").number(s.coverage);
    w.key("min_spacing_mm").number(s.min_spacing_mm);
    w.key("nn_mean_normalized").number(s.nn_mean_normalized).key("low_frequency_ratio").number(s.low_frequency_ratio);
}

// The keys of one run: its statistics, per class too.
void run_json(JsonWriter& w, const std::string& file, const Analysis& a) {
    w.key("file").string(file);
    stats_json(w, a.all);
    w.key("overlapping_pairs").integer(static_cast<long long>(a.overlapping_pairs)).key("classes").begin_array();
    for (std::size_t c = 0; c < a.classes.size(); ++c) {
        w.begin_object().key("class").integer(static_cast<long long>(c));
        w.key("share").number(static_cast<double>(a.classes[c].count) / a.all.count);
        stats_json(w, a.classes[c]);
        w.end_object();
    }
    w.end_array();
}

void radial_json(JsonWriter& w, const SetSpectrum& s) {
    w.begin_object().key("frequency").numbers(s.radial.freq).key("power").numbers(s.radial.mean);
    w.key("anisotropy_db").numbers(s.radial.anisotropy_db).end_object();
}

void spectrum_json(JsonWriter& w, const SetSpectrum& s, const Figures& f) {
    w.begin_object().key("runs").integer(static_cast<long long>(s.runs));
    w.key("principal_frequency_per_mm").number(s.principal_frequency);
    w.key("power_below_principal").number(s.power_below_principal);
    w.key("white_noise_anisotropy_db").number(s.runs ? s.white_noise_anisotropy_db() : NAN).key("radial");
    radial_json(w, s);
    path_or_null(w, "spectrum_png", f.spectrum_png);
    path_or_null(w, "radial_png", f.radial_png);
    w.end_object();
}

// One run: its keys at the top level (as before several runs were taken); several: "runs".
std::string to_json(const std::vector<Run>& runs, const std::vector<Analysis>& a, const sampler::Warp& warp,
                    const sampler::RunSpectra& sp, const std::vector<Figures>& figures) {
    JsonWriter w;
    w.begin_object();
    std::vector<std::string> files;
    for (const Run& r : runs) files.push_back(r.file);
    w.key("files").strings(files);
    const sampler::Repeat& rep = a[0].repeat;
    w.key("tile_mm").numbers({rep.width, rep.height}).key("repeat").string(rep.kind).key("toroidal").boolean(rep.periodic);
    w.key("warp").numbers({warp.sx, warp.sy});
    if (runs.size() == 1) {
        run_json(w, runs[0].file, a[0]);
    } else {
        w.key("runs").begin_array();
        for (std::size_t i = 0; i < runs.size(); ++i) run_json(w.begin_object(), runs[i].file, a[i]), w.end_object();
        w.end_array();
    }
    w.key("radial_spectrum");  // of the union, averaged over the runs
    radial_json(w, sp.all);
    path_or_null(w, "spectrum_png", figures.empty() ? fs::path() : figures[0].spectrum_png);
    w.key("spectra").begin_object().key("all");
    spectrum_json(w, sp.all, figures.empty() ? Figures{} : figures[0]);
    w.key("classes").begin_array();
    for (std::size_t c = 0; c < sp.classes.size(); ++c)
        spectrum_json(w, sp.classes[c], figures.empty() ? Figures{} : figures[c + 1]);
    w.end_array().end_object();
    // The sample set the report describes: each file's name (no folders) and the digest the run
    // manifest takes of input bytes (job/manifest.hpp), so a report names its CSVs wherever it is.
    w.key("provenance").begin_object().key("software").string(print::kSoftware).key("inputs").begin_array();
    for (const Run& r : runs)
        w.begin_object().key("name").string(fs::path(r.file).filename().string())
            .key("hash").string(job::Digest().add_file(r.file).hex()).end_object();
    return w.end_array().end_object().end_object().str() + "\n";
}

void print_row(std::ostream& o, const std::string& name, const SetStats& s, double share) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %-8s %8zu  %6.3f  %6.3f  %8.3f  %12.4f  %10.3f  %10.3f\n", name.c_str(), s.count,
                  share, s.rho, s.coverage, s.min_spacing_mm, s.nn_mean_normalized, s.low_frequency_ratio);
    o << buf;
}

void print_run(std::ostream& o, const std::string& file, const Analysis& a) {
    o << file << ": " << a.all.count << " samples in " << a.repeat.width << " x " << a.repeat.height << " mm"
      << " (repeat " << a.repeat.kind << (a.repeat.periodic ? ", wrapped" : ", no wrap") << ")\n";
    o << "  set         count   share     rho  coverage  min spacing mm  nn mean/norm  low-freq power\n";
    print_row(o, "all", a.all, 1.0);
    for (std::size_t c = 0; c < a.classes.size(); ++c)
        print_row(o, "class " + std::to_string(c), a.classes[c], static_cast<double>(a.classes[c].count) / a.all.count);
    o << "  overlapping proxy pairs (> 1e-6 mm): " << a.overlapping_pairs << "\n";
}

void print_text(std::ostream& o, const std::vector<Run>& runs, const std::vector<Analysis>& a, const sampler::Warp& warp,
                const sampler::RunSpectra& sp, const std::vector<Figures>& figures) {
    if (!warp.identity()) o << "warped back by x " << warp.sx << ", y " << warp.sy << " (thesis appendix A.2)\n";
    for (std::size_t i = 0; i < runs.size(); ++i) print_run(o, runs[i].file, a[i]);
    o << "(rho = min spacing / sqrt(2 area / (sqrt 3 count)): ~0.75+ for maximal blue noise, 1 for a hexagonal grid;\n"
         " coverage = proxy area / tile area; nn mean/norm: 0.5 for white noise, ~0.75-0.9 for blue noise;\n"
         " low-freq power: 1 for white noise)\n";
    o << "spectra, mean of " << runs.size() << " run" << (runs.size() == 1 ? "" : "s")
      << " (power below the principal frequency sqrt(count / area): 1 for white noise, near 0 for blue noise):\n";
    o << "  set       principal /mm  power below\n";
    for (std::size_t i = 0; i <= sp.classes.size(); ++i) {
        const SetSpectrum& s = i ? sp.classes[i - 1] : sp.all;
        char buf[96];
        std::snprintf(buf, sizeof buf, "  %-8s  %13.4f  %11.3f\n", i ? ("class " + std::to_string(i - 1)).c_str() : "all",
                      s.principal_frequency, s.power_below_principal);
        o << buf;
    }
    o << "radial power spectrum of all samples (frequency in units of the principal frequency):\n";
    char white[48];
    std::snprintf(white, sizeof white, "%.2f", sp.all.white_noise_anisotropy_db());
    o << "  frequency  power  anisotropy dB (white noise " << white << ")\n";
    for (std::size_t i = 0; i < sp.all.radial.freq.size(); ++i) {
        if (!(sp.all.radial.samples[i] > 0)) continue;  // no frequency of the tile falls in this ring
        char buf[96];
        std::snprintf(buf, sizeof buf, "  %9.3f  %5.2f  %6.2f\n", sp.all.radial.freq[i], sp.all.radial.mean[i],
                      sp.all.radial.anisotropy_db[i]);
        o << buf;
    }
    for (const Figures& f : figures)
        if (!f.radial_png.empty()) o << f.name << ": " << f.spectrum_png.string() << ", " << f.radial_png.string() << "\n";
}

}  // namespace

int analyze_command(const Args& args) {
    po::options_description desc("Options");
    std::vector<std::string> files;
    std::string out_dir, size, repeat, warp_text;
    desc.add_options()("samples", po::value(&files),
                       "samples CSVs (x_mm,y_mm,class,angle_deg,a_mm,b_mm), runs of one tile")(
        "size", po::value(&size),
        "W,H: the tile in mm (default: from the CSV's '# repeat=' line, else the points' bounding box, no wrap)")(
        "repeat", po::value(&repeat),
        "the tile's repeat: straight (default with --size), half-drop, half-brick, drop:F, brick:F, mirror, none, center")(
        "warp", po::value(&warp_text),
        "warp anisotropic sets back before the analysis: SX,SY scales x and y, auto takes it from the proxies")(
        "out", po::value(&out_dir),
        "write DIR/<name>.spectrum.png and <name>.radial.png (and .classK. ones per class), <name> the first CSV's stem")(
        "json", "print one JSON object instead of the table");
    po::positional_options_description pos;
    pos.add("samples", -1);
    po::variables_map vm;
    if (!parse_options(args,
                       "tessera analyze SAMPLES.csv... [--size W,H] [--repeat KIND] [--warp auto|SX,SY] [--out DIR] [--json]",
                       desc, pos, vm))
        return 0;
    if (files.empty()) throw Error("tessera analyze: no samples file given (see --help)");

    std::vector<Run> runs;
    for (const std::string& f : files) runs.push_back(read_run(f, vm, size, repeat));
    check_same_tile(runs);
    sampler::Warp warp;
    if (vm.count("warp")) {
        const std::optional<sampler::Warp> given = parse_warp(warp_text);
        if (given) {
            warp = *given;
        } else {
            std::vector<sampler::ProxySample> pooled;
            for (const Run& r : runs) pooled.insert(pooled.end(), r.samples.begin(), r.samples.end());
            warp = sampler::warp_from_proxies(pooled);
        }
    }
    const sampler::Repeat domain = sampler::warp_repeat(runs[0].repeat, warp);
    if (domain.width > kMaxSideMm || domain.height > kMaxSideMm)
        throw Error("--warp " + warp_text + " makes the tile larger than 1000000 mm (1 km) a side");
    const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::vector<sampler::ProxySample>> sets;
    std::vector<Analysis> analyses;
    for (const Run& r : runs) {
        sets.push_back(sampler::warp_samples(r.samples, warp));
        analyses.push_back(sampler::analyze_samples(sets.back(), domain, kAnalysisHalf, threads));
    }
    const sampler::RunSpectra spectra =
        sampler::run_spectra(sets, domain, kSpectraHalf, threads);

    std::vector<Figures> figures;
    if (!out_dir.empty()) {
        // Every picture is made before the first is written, and they are committed as a set,
        // so a failure leaves none.
        figures = make_figures(out_dir, fs::path(files[0]).stem().string(), spectra);
        std::vector<fs::path> targets;
        for (const Figures& f : figures)
            if (!f.radial_png.empty()) targets.push_back(f.spectrum_png), targets.push_back(f.radial_png);
        OutputSet set(targets);
        for (const Figures& f : figures)
            if (!f.radial_png.empty())
                write_file_atomic(f.spectrum_png, f.spectrum_bytes), write_file_atomic(f.radial_png, f.radial_bytes);
        set.commit();
    }
    if (vm.count("json"))
        std::cout << to_json(runs, analyses, warp, spectra, figures);
    else
        print_text(std::cout, runs, analyses, warp, spectra, figures);
    return 0;
}

}  // namespace tessera::cli
