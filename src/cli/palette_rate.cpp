// `tessera palette rate (--palette "…" | --csv FILE [--out FILE]) [--model M] [--json]`
#include <algorithm>
#include <iostream>
#include <thread>

#include "cli/options.hpp"
#include "cli/palette_verbs.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "palette/palette_csv.hpp"

namespace tessera::cli {

using namespace tessera::palette;

int palette_rate(const Args& args) {
    po::options_description desc("Options");
    std::string palette_text, model_path, csv, out;
    unsigned jobs = 0;
    desc.add_options()("palette,p", po::value(&palette_text), "colours, e.g. \"#1E8921 #1646AE #EACA08\" (1 to 12)")(
        "csv", po::value(&csv), "rate every row of a CSV with columns c1..cN (other columns ignored)")(
        "out,o", po::value(&out), "with --csv: write the ratings there (CSV: line,colors,rating) instead of stdout")(
        "model,m", po::value(&model_path), "model file (default: models/default)")(
        "jobs,j", po::value(&jobs)->default_value(jobs), "with --csv: threads rating the rows (0: all cores)")(
        "json", "print one JSON object: {\"rating\": R, \"colors\": [...]}, or with --csv "
                "{\"n\": N, \"ratings\": [{\"line\": L, \"rating\": R, \"colors\": [...]}, ...]}");
    po::variables_map vm;
    if (!parse_options(args, "tessera palette rate (--palette \"#RRGGBB ...\" | --csv FILE [--out FILE]) [--model M] [--json]",
                       desc, {}, vm))
        return 0;
    if (vm.count("palette") == vm.count("csv"))
        throw Error("tessera palette rate: give exactly one of --palette or --csv (see --help)");
    const bool json = vm.count("json") > 0;
    if (vm.count("csv")) {
        if (!out.empty()) require_output_folder(out);
        const auto rows = read_palette_csv(csv, false);
        const Model m = load_model_option(model_path);
        // --out always gets the CSV; --json prints the object on stdout, with or without --out.
        // Each is made only when it goes somewhere (a big CSV's text is most of the output work).
        const bool csv_text = !out.empty() || !json;
        JsonWriter w;
        std::string text = csv_text ? "line,colors,rating\n" : "";
        if (json) w.begin_object().key("n").integer(static_cast<long long>(rows.size())).key("ratings").begin_array();
        // Rated in blocks on threads, printed in order: the output does not depend on --jobs.
        std::vector<double> ratings(rows.size());
        constexpr size_t kBlock = 4096;
        const int blocks = static_cast<int>((rows.size() + kBlock - 1) / kBlock);
        parallel_for(blocks, jobs ? static_cast<int>(jobs) : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())),
                     [&](int b) {
                         for (size_t i = b * kBlock; i < std::min(rows.size(), (b + 1) * kBlock); ++i) ratings[i] = m.rate(rows[i].palette);
                     });
        for (size_t k = 0; k < rows.size(); ++k) {
            const auto& row = rows[k];
            const double r = ratings[k];
            if (json) {
                w.begin_object().key("line").integer(row.line).key("rating").number(r).key("colors");
                json_colors(w, row.palette);
                w.end_object();
            }
            if (csv_text) {
                (text += std::to_string(row.line)) += ',';
                for (int i = 0; i < row.palette.size; ++i) (text += i ? " " : "") += to_hex(row.palette[i]);
                ((text += ',') += json_number(r)) += '\n';
            }
        }
        if (!out.empty()) write_file_atomic(out, text);
        if (json) std::cout << w.end_array().end_object().str() << "\n";
        else if (out.empty()) std::cout << text;
        return 0;
    }
    const Palette p = palette_option(palette_text);
    const double r = load_model_option(model_path).rate(p);
    if (json) {
        JsonWriter w;
        w.begin_object().key("rating").number(r).key("colors");
        json_colors(w, p);
        std::cout << w.end_object().str() << "\n";
    } else {
        std::cout << json_number(r) << "\n";
    }
    return 0;
}

}  // namespace tessera::cli
