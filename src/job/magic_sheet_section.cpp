#include "job/magic_sheet_section.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/json.hpp"
#include "core/png.hpp"
#include "core/parallel.hpp"
#include "job/image_input.hpp"
#include "job/profile_key.hpp"
#include "print/pdf_finish.hpp"

namespace fs = std::filesystem;

namespace tessera::job {

namespace {

constexpr int kMaxShares = 16;
constexpr int kMaxCopies = 20;
constexpr int kMaxDotsPerSubpixel = 64;

bool fits(const print::OutputProfile& profile, cv::Size input, int k) {
    const cv::Size max = print::largest_input(profile, k);
    return input.width <= max.width && input.height <= max.height;
}

double mm_per_dot(const print::OutputProfile& profile) { return 25.4 / profile.dpi; }

// The worst stack's tolerance (mm) at k dots per subpixel.
double set_tolerance_mm(const evcs::MagicSheetSet& set, const print::OutputProfile& profile, int k) {
    int dots = 2 * k;
    for (const evcs::StackAlignment& a : set.alignment) dots = std::min(dots, a.tolerance_dots(k));
    return dots * mm_per_dot(profile);
}

// The smallest k whose tolerance reaches alignment_mm (0: none up to 64).
int dots_reaching(const MagicSheetJob& job, const evcs::MagicSheetSet& set) {
    for (int k = 1; k <= kMaxDotsPerSubpixel; ++k)
        if (set_tolerance_mm(set, job.profile, k) >= job.alignment_mm - 1e-9) return k;
    return 0;
}

// The layout the set is printed with and what the report warns about: dots_per_subpixel as
// given (a warning when its tolerance is short of alignment_mm) or the smallest that reaches
// alignment_mm, refused when that does not fit the page.
struct Design {
    print::ShareLayout layout;
    std::vector<std::string> warnings;
};

Design design(const MagicSheetJob& job, const evcs::MagicSheetSet& set) {
    const cv::Size size = job.inputs.common.size();
    const int needed = dots_reaching(job, set);
    const std::string goal = "alignment_mm = " + json_number(job.alignment_mm) + " mm";
    if (job.dots_per_subpixel_given) {
        Design d{job.layout, {}};
        const int k = job.layout.dots_per_subpixel;
        const double tol = set_tolerance_mm(set, job.profile, k);
        if (tol < job.alignment_mm - 1e-9)
            d.warnings.push_back("the stacks survive a misregistration of " + json_number(tol) +
                                 " mm at dots_per_subpixel = " + std::to_string(k) + ", less than " + goal +
                                 (needed ? "; " + std::to_string(needed) + " dots per subpixel reach it" : ""));
        return d;
    }
    int k_fit = 0;
    while (k_fit < kMaxDotsPerSubpixel && fits(job.profile, size, k_fit + 1)) ++k_fit;
    const std::string set_name = "a " + std::to_string(size.width) + "x" + std::to_string(size.height) + " set";
    const std::string at_most = "at the most dots per subpixel that fit '" + job.profile.name + "' (" +
                                std::to_string(k_fit) + ") its stacks survive " +
                                json_number(set_tolerance_mm(set, job.profile, k_fit)) + " mm";
    if (!needed) throw Error(set_name + " cannot reach " + goal + " at any dots_per_subpixel; " + at_most, job.alignment_pos);
    if (needed > k_fit) {
        const cv::Size max = print::largest_input(job.profile, needed);
        throw Error(set_name + " needs " + std::to_string(needed) + " dots per subpixel to reach " + goal + " (" +
                        json_number(set_tolerance_mm(set, job.profile, needed)) + " mm there), which does not fit; " +
                        at_most + "; the largest input that fits at " + std::to_string(needed) + " is " +
                        std::to_string(max.width) + "x" + std::to_string(max.height) +
                        " pixels (or lower alignment_mm, or set dots_per_subpixel" +
                        (job.inputs.arrangement == evcs::Arrangement::plain
                             ? std::string(", or arrangement = \"tolerant\", which needs about 0.6 times the dots)")
                             : std::string(")")),
                    job.alignment_pos);
    }
    return {print::share_layout(job.profile, size, needed, job.alignment_pos), {}};
}

// Paths in an array key, relative to the job file, each an existing file.
std::string figures_json(const evcs::SheetFigures& f) {
    return "{\"mssim\": " + json_number(f.mssim) + ", \"psnr_db\": " + json_number(f.psnr_db) + "}";
}

std::string sheet_name(std::size_t k) { return k == 0 ? "common" : "share" + std::to_string(k); }
std::string shifted_preview_name(const MagicSheetJob& job, std::size_t stack) {
    return job.name + "-stack" + std::to_string(stack) + "-shifted.png";
}

std::string report_json(const MagicSheetJob& job, const evcs::MagicSheetSet& set, const Design& design,
                        const print::Provenance& provenance) {
    const evcs::MagicSheetReport& r = set.report;
    std::ostringstream o;
    o << "{\n  \"name\": " << json_string(job.name) << ",\n  \"mode\": \"" << name_of(evcs::kSheetModeNames, job.inputs.mode)
      << "\",\n  \"halftone\": \"" << name_of(evcs::kHalftoneNames, job.inputs.halftone)
      << "\",\n  \"input_size\": [" << job.inputs.common.cols << ", " << job.inputs.common.rows << "],\n"
      << "  \"arrangement\": \"" << name_of(evcs::kArrangementNames, job.inputs.arrangement) << "\",\n"
      << "  \"optimized\": " << (job.optimize ? "true" : "false")
      << ",\n  \"profile\": " << json_string(job.profile.name) << ",\n  \"dpi\": " << job.profile.dpi
      << ",\n  \"dots_per_subpixel\": " << design.layout.dots_per_subpixel
      << ", \"dots_per_subpixel_chosen\": " << (job.dots_per_subpixel_given ? "false" : "true")
      << ", \"alignment_mm\": " << json_number(job.alignment_mm) << ",\n  \"image_size_px\": ["
      << design.layout.image_width_px << ", " << design.layout.image_height_px << "],\n  \"warnings\": [";
    for (std::size_t w = 0; w < design.warnings.size(); ++w)
        o << (w ? ", " : "") << json_string(design.warnings[w]);
    o << "],\n"
      << "  \"protocol\": \"each sheet blurred with a 5x5 Gaussian, compared with its cover scaled to the sheet size "
         "(bilinear): MSSIM (Wang et al. 2004, 11x11 Gaussian window) and PSNR; colour sheets in luma\",\n"
      << "  \"alignment_protocol\": \"the share sheet moved against the common sheet by whole printer dots (x, y "
         "and diagonals, up to two subpixels), simulated on the printed bitmaps with clear film around them; the "
         "light of every dot of the stack (luma for colour) correlated with the secret scaled to the sheet "
         "(bilinear); tolerance: the largest shift keeping at least half the aligned dot correlation in all 8 "
         "directions\",\n"
      << "  \"sheets\": [\n";
    for (std::size_t k = 0; k < set.sheets.size(); ++k) {
        o << "    {\"sheet\": \"" << sheet_name(k)
          << "\", \"pdf\": " << json_string(job.name + "-" + sheet_name(k) + ".pdf")
          << ", \"without_optimization\": " << figures_json(r.unoptimised[k]);
        if (!r.optimised.empty()) o << ", \"with_optimization\": " << figures_json(r.optimised[k]);
        o << "}" << (k + 1 < set.sheets.size() ? "," : "") << "\n";
    }
    o << "  ],\n  \"stacks\": [\n";
    const double mm = mm_per_dot(job.profile);
    for (std::size_t i = 0; i < set.alignment.size(); ++i) {
        const evcs::AlignmentFigures a = set.alignment[i].figures(design.layout.dots_per_subpixel);
        o << "    {\"stack\": \"stack" << i + 1 << "\", \"sheets\": [\"common\", \"share" << i + 1
          << "\"], \"secret_correlation\": " << json_number(r.stack_secret_correlation[i])
          << ", \"dot_correlation\": " << json_number(a.aligned)
          << ", \"alignment_tolerance_mm\": " << json_number(a.tolerance_dots * mm)
          << ", \"alignment_tolerance_dots\": " << a.tolerance_dots << ", \"shifted_preview\": "
          << json_string(shifted_preview_name(job, i + 1)) << ",\n      \"shifts\": [";
        for (std::size_t s = 0; s < a.shifts.size(); ++s) {
            const evcs::ShiftFigure& f = a.shifts[s];
            o << (s % 4 == 0 ? "\n        " : " ") << "{\"dx_dots\": " << f.dx_dots << ", \"dy_dots\": " << f.dy_dots
              << ", \"dx_mm\": " << json_number(f.dx_dots * mm) << ", \"dy_mm\": "
              << json_number(f.dy_dots * mm) << ", \"correlation\": " << json_number(f.correlation) << "}"
              << (s + 1 < a.shifts.size() ? "," : "");
        }
        o << "]}" << (i + 1 < set.alignment.size() ? "," : "") << "\n";
    }
    o << "  ],\n  \"leakage_bits_per_block\": {\"without_optimization\": " << json_number(r.leakage_unoptimised);
    if (!r.optimised.empty())
        o << ", \"with_optimization\": " << json_number(r.leakage_optimised)
          << ", \"bound\": " << json_number(evcs::OptimiseOptions{}.max_leakage) << ", \"guard_retries\": " << r.leakage_retries
          << ", \"guard_fell_back\": " << (r.leakage_fallback ? "true" : "false");
    JsonWriter made;  // the record as every report has it (print/provenance.hpp), last
    o << "},\n  \"provenance\": " << print::provenance_json(made, provenance).str() << "\n}\n";
    return o.str();
}


}  // namespace

MagicSheetJob parse_magic_sheet(TableReader& t, const std::string& name) {
    MagicSheetJob job;
    job.name = name;
    job.inputs.mode = t.choice("mode", evcs::kSheetModeNames).value_or(evcs::SheetMode::gray);
    job.inputs.halftone = t.choice("halftone", evcs::kHalftoneNames).value_or(evcs::Halftone::ostromoukhov);
    t.require(job.inputs.mode != evcs::SheetMode::binary || !t.has("halftone"), "halftone",
              "does not apply to mode = 'binary' (binary images are not halftoned)");
    const auto common = t.input_file("common");
    t.require(common.has_value(), "common", "is required (the common share's cover image)");
    const std::vector<fs::path> shares = t.input_files("shares");
    const std::vector<fs::path> secrets = t.input_files("secrets");
    t.require(!shares.empty() && shares.size() <= kMaxShares, "shares", "must list 1 to 16 cover images");
    t.require(secrets.size() == shares.size(), "secrets",
              "must list one secret per share (" + std::to_string(shares.size()) + "), not " +
                  std::to_string(secrets.size()));
    job.inputs.arrangement = t.choice("arrangement", evcs::kArrangementNames).value_or(evcs::Arrangement::plain);
    const bool optimizable = evcs::scheme(job.inputs.arrangement).optimizable;
    job.optimize = t.boolean("optimize").value_or(optimizable);
    t.require(optimizable || !job.optimize, "optimize",
              std::string("cannot be true with arrangement = '") +
                  name_of(evcs::kArrangementNames, job.inputs.arrangement) +
                  "' (the optimiser would undo its super-blocks; leave optimize out or false)");
    const std::string profile_name = t.string("profile").value_or("transparency-a4-600dpi");
    const auto dpi = t.integer("dpi");
    const auto given_k = t.integer("dots_per_subpixel");
    const auto k = given_k.value_or(1);
    t.require(k >= 1 && k <= kMaxDotsPerSubpixel, "dots_per_subpixel", "must be a whole number from 1 to 64");
    job.dots_per_subpixel_given = given_k.has_value();
    const auto alignment = t.number("alignment_mm");
    t.require(!alignment || *alignment > 0, "alignment_mm", "must be a positive number of millimetres");
    const auto copies = t.integer("copies").value_or(1);
    t.require(copies >= 1 && copies <= kMaxCopies, "copies", "must be a whole number from 1 to 20");
    job.copies = static_cast<int>(copies);
    t.finish();

    job.profile = load_profile(t, profile_name);
    t.require(job.profile.has_page(), "profile", "'" + profile_name + "' has no page (page_size_pt): Magic Sheets need one");
    if (dpi) {
        t.require(*dpi >= 72 && *dpi <= 9600, "dpi", "must be a whole number from 72 to 9600");
        job.profile.dpi = static_cast<int>(*dpi);
        t.require(job.profile.page_width_px() >= 0 && job.profile.page_height_px() >= 0 && job.profile.margin_px() >= 0,
                  "dpi",
                  "= " + std::to_string(*dpi) + " does not put the page of profile '" + job.profile.name +
                      "' on whole device pixels (try a multiple of 24)");
    }

    // Every image must have the common image's size: no silent resizing.
    job.inputs.common = read_input_image(*common, t.pos("common"));
    auto load = [&](const std::vector<fs::path>& files, const std::string& key, std::vector<cv::Mat>& out) {
        for (std::size_t i = 0; i < files.size(); ++i) {
            out.push_back(read_input_image(files[i], t.pos(key)));
            const cv::Size s = out.back().size(), c = job.inputs.common.size();
            t.require(s == c, key,
                      "item " + std::to_string(i + 1) + " (" + files[i].filename().string() + ") is " +
                          std::to_string(s.width) + "x" + std::to_string(s.height) + ", but the common image is " +
                          std::to_string(c.width) + "x" + std::to_string(c.height) +
                          ": all images of a set must have one size");
        }
    };
    load(shares, "shares", job.inputs.covers);
    load(secrets, "secrets", job.inputs.secrets);
    const cv::Size size = job.inputs.common.size();
    t.require(size.width >= 11 && size.height >= 11, "common", "is smaller than 11x11 pixels, too small to measure");
    job.layout = print::share_layout(job.profile, size, static_cast<int>(k), t.pos(dpi ? "dpi" : "profile"));
    job.alignment_mm = alignment ? *alignment : job.profile.alignment_mm > 0 ? job.profile.alignment_mm : 0.2;
    job.alignment_pos = t.pos(alignment ? "alignment_mm" : "profile");
    // No stack keeps its secret beyond two subpixels (alignment.hpp): refuse what no k can reach.
    int k_fit = 0;
    while (k_fit < kMaxDotsPerSubpixel && fits(job.profile, size, k_fit + 1)) ++k_fit;
    const double reachable = 2 * k_fit * 25.4 / job.profile.dpi;
    t.require(!alignment || *alignment <= reachable, "alignment_mm",
              "= " + json_number(alignment.value_or(0)) + " mm is more than a " + std::to_string(size.width) + "x" +
                  std::to_string(size.height) + " set on '" + job.profile.name + "' can survive (at most " +
                  json_number(reachable) + " mm, two subpixels at " + std::to_string(k_fit) +
                  " dots per subpixel, the most that fit)");
    return job;
}

void run_magic_sheet(const MagicSheetJob& job, const Context& context) {
    evcs::OptimiseOptions options;
    options.threads = static_cast<int>(context.threads);
    if (context.progress) std::cerr << job.name << ": encoding" << (job.optimize ? " and optimising" : "") << "\n";
    const evcs::MagicSheetSet set =
        evcs::make_magic_sheets(job.inputs, job.optimize, options, context.rng("magic_sheet", job.name));
    const Design d = design(job, set);
    if (context.progress)
        for (const std::string& w : d.warnings) std::cerr << job.name << ": warning: " << w << "\n";

    // Everything is produced in memory first (one file per task, on every core), so a failure
    // leaves no partial set behind.
    // In the order of magic_sheet_outputs().
    std::vector<std::function<std::string()>> tasks;
    // Provenance in every file: the PDFs' Info and XMP (not PDF/X: shares are 1-bit DeviceCMYK
    // images for film, with no output intent to declare), the PNGs' tEXt chunks.
    print::PrintSettings finish;
    finish.provenance = context.provenance;
    const PngOptions png{0, context.provenance.fields(), {}};
    const PngOptions indexed{0, png.text, evcs::preview_palette(set.sheets[0].size())};
    const std::vector<std::string> names = magic_sheet_outputs(job);
    for (std::size_t k = 0; k < set.sheets.size(); ++k) {
        tasks.emplace_back([&, k] {
            return print::finish_pdf(print::share_pdf(set.sheets[k], d.layout, job.profile, job.name + ": " + sheet_name(k),
                                                      job.copies),
                                     finish, {sheet_name(k), {}, {}});
        });
        tasks.emplace_back([&, k] { return tessera::png_bytes(evcs::preview_indices(set.sheets[k]), indexed); });
    }
    // Each stack (the set keeps none: made as its preview goes), then again with the
    // share sheet moved diagonally by its tolerance.
    const std::size_t stacks = set.alignment.size();
    for (std::size_t i = 0; i < stacks; ++i)
        tasks.emplace_back([&, i] {
            return tessera::png_bytes(evcs::preview_indices(set.sheets[0], &set.sheets[i + 1]), indexed);
        });
    for (std::size_t i = 0; i < stacks; ++i)
        tasks.emplace_back([&, i] {
            const int k = d.layout.dots_per_subpixel, t = set.alignment[i].tolerance_dots(k);
            return tessera::png_bytes(evcs::shifted_stack_preview(set.sheets[0], set.sheets[i + 1], t, t, k), png);
        });
    tasks.emplace_back([&] { return report_json(job, set, d, context.provenance); });
    if (names.size() != tasks.size()) throw std::logic_error("magic sheet outputs out of step with their list");
    std::vector<std::string> files(tasks.size());
    parallel_for(static_cast<int>(tasks.size()), options.threads, [&](int t) { files[t] = tasks[t](); });
    for (std::size_t i = 0; i < files.size(); ++i) write_file_atomic(context.output_dir / names[i], files[i]);
}

Estimate estimate_magic_sheet(const MagicSheetJob& job) {
    // Memory measured by bench/estimate_bench.cpp (`build/bench_estimate_bench magic`,
    // 2026-12-22, the project's 2-core machine at load 8; peak resident set of `tessera run`,
    // two shares, dots_per_subpixel = 1): unoptimised grey sets of 256^2 to 2048^2 pixels peak at
    // 34 + 17 bytes a subpixel (MiB: 34, 96, 300), colour ones at 28 + 27 (37, 136, 460): the
    // sheets (a byte a subpixel and plane), the 8-bit inputs, and the previews and files being
    // encoded, two at once (about 6 bytes a subpixel each, 4 more for the files held and the
    // figures' bands). Optimised (128^2 and 256^2 grey and colour, and 2290 MiB for 2048^2 grey),
    // the optimiser's fields take about 50 bytes a subpixel of each sheet, one plane at a time,
    // instead. The estimate is 1.1 to 1.4 times those peaks. Times: about 40 us per optimised
    // subpixel; a share PDF is built uncompressed (4 bits per device pixel, twice over) by each
    // core at once, about 20 ns per device pixel, and held compressed until the set is written
    // (k x k blocks of dots: 16 times smaller at least).
    constexpr double kEncodingBytes = 6, kHeldBytes = 4, kOptimiserBytes = 50;
    const double subpixels = 4.0 * job.inputs.common.cols * job.inputs.common.rows;
    const double sheets = 1.0 + static_cast<double>(job.inputs.covers.size());
    const double planes = job.inputs.mode == evcs::SheetMode::color ? 3 : 1;
    double inputs = static_cast<double>(job.inputs.common.total() * job.inputs.common.elemSize());
    for (const auto* set : {&job.inputs.covers, &job.inputs.secrets})
        for (const cv::Mat& m : *set) inputs += static_cast<double>(m.total() * m.elemSize());
    // Unless given, dots_per_subpixel is chosen after encoding (design()): at most the most that fit.
    int k = job.layout.dots_per_subpixel;
    if (!job.dots_per_subpixel_given)
        while (k < kMaxDotsPerSubpixel && fits(job.profile, job.inputs.common.size(), k + 1)) ++k;
    const double pdf_bytes = subpixels * k * k * 0.5;
    const double building = std::min(sheets, std::max(1.0, double(std::thread::hardware_concurrency())));
    const double working = std::max(kHeldBytes + building * kEncodingBytes, job.optimize ? sheets * kOptimiserBytes : 0);
    Estimate e;
    e.memory = kBaseMemory + inputs + subpixels * (sheets * planes + working) + building * pdf_bytes * 2 +
               sheets * pdf_bytes / 16;
    e.seconds = (job.optimize ? sheets * subpixels * 40e-6 : sheets * subpixels * 1e-6) + sheets * pdf_bytes * 2 * 20e-9;
    e.output = sheets * pdf_bytes / 16 + (2 * sheets - 1) * subpixels * 3;
    return e;
}

std::vector<std::string> magic_sheet_outputs(const MagicSheetJob& job) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k <= job.inputs.covers.size(); ++k) {
        names.push_back(job.name + "-" + sheet_name(k) + ".pdf");
        names.push_back(job.name + "-" + sheet_name(k) + ".png");
    }
    for (std::size_t i = 1; i <= job.inputs.secrets.size(); ++i) names.push_back(job.name + "-stack" + std::to_string(i) + ".png");
    for (std::size_t i = 1; i <= job.inputs.secrets.size(); ++i) names.push_back(shifted_preview_name(job, i));
    names.push_back(job.name + ".report.json");
    return names;
}

Section magic_sheet_section(TableReader& table, const std::string& name) {
    auto job = std::make_shared<const MagicSheetJob>(parse_magic_sheet(table, name));
    return {magic_sheet_outputs(*job), [job](const Context& context) { run_magic_sheet(*job, context); },
            estimate_magic_sheet(*job)};
}

}  // namespace tessera::job
