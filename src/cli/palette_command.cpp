// `tessera palette rate|eval|train ...`: the palette rating model (thesis ch. 4.2).
// suggest, reorder and customize are named in the CLI contract but not implemented yet:
// they are a usage error (exit 2), never a silent success.
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "cli/options.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json.hpp"
#include "palette/evaluation.hpp"
#include "palette/model.hpp"
#include "palette/palette_csv.hpp"
#include "palette/trainer.hpp"

namespace tessera::cli {

namespace {

using namespace tessera::palette;

const char* kUsage =
    "Usage: tessera palette VERB [OPTIONS]\n\n"
    "Verbs:\n"
    "  rate      rate a palette of 1 to 12 colours (or every palette of a CSV) on the 1-5 scale\n"
    "  eval      compare the model's ratings with the ratings of a CSV (r, MAE, MSE)\n"
    "  train     train a rating model from rated palettes\n"
    "  suggest, reorder, customize   not implemented yet\n\n"
    "`tessera palette VERB --help` describes a verb. The default model is models/default of\n"
    "the source tree tessera was built from.\n";

std::string json_colours(const Palette& p) {
    std::string s = "[";
    for (int i = 0; i < p.size; ++i) s += std::string(i ? "," : "") + "\"" + to_hex(p[i]) + "\"";
    return s + "]";
}

Model load(const std::string& path) { return load_model(path.empty() ? default_model_path() : std::filesystem::path(path)); }

int rate(const Args& args) {
    po::options_description desc("Options");
    std::string palette_text, model_path, csv, out;
    desc.add_options()("palette,p", po::value(&palette_text), "colours, e.g. \"#1E8921 #1646AE #EACA08\" (1 to 12)")(
        "csv", po::value(&csv), "rate every row of a CSV with columns c1..cN (other columns ignored)")(
        "out,o", po::value(&out), "with --csv: write the ratings there (CSV: line,colors,rating) instead of stdout")(
        "model,m", po::value(&model_path), "model file (default: models/default)")(
        "json", "print one JSON object: {\"rating\": R, \"colors\": [...]}, or with --csv "
                "{\"n\": N, \"ratings\": [{\"line\": L, \"rating\": R, \"colors\": [...]}, ...]}");
    po::variables_map vm;
    if (!parse_options(args, "tessera palette rate (--palette \"#RRGGBB ...\" | --csv FILE [--out FILE]) [--model M] [--json]",
                       desc, {}, vm))
        return 0;
    if (palette_text.empty() == csv.empty())
        throw Error("tessera palette rate: give exactly one of --palette or --csv (see --help)");
    const bool json = vm.count("json") > 0;
    if (!csv.empty()) {
        const auto rows = read_palette_csv(csv, false);
        const Model m = load(model_path);
        std::string text = json ? "{\"n\": " + std::to_string(rows.size()) + ", \"ratings\": [" : "line,colors,rating\n";
        for (size_t i = 0; i < rows.size(); ++i) {
            const double r = m.rate(rows[i].palette);
            if (json)
                text += std::string(i ? ", " : "") + "{\"line\": " + std::to_string(rows[i].line) + ", \"rating\": " + json_number(r) +
                        ", \"colors\": " + json_colours(rows[i].palette) + "}";
            else
                text += std::to_string(rows[i].line) + "," + palette_to_hex_list(rows[i].palette) + "," + json_number(r) + "\n";
        }
        if (json) text += "]}\n";
        if (out.empty()) std::cout << text;
        else write_file_atomic(out, text);
        return 0;
    }
    const Palette p = parse_palette(palette_text);
    const double r = load(model_path).rate(p);
    if (json) std::cout << "{\"rating\": " << json_number(r) << ", \"colors\": " << json_colours(p) << "}\n";
    else std::cout << json_number(r) << "\n";
    return 0;
}

int eval(const Args& args) {
    po::options_description desc("Options");
    std::string data, model_path;
    desc.add_options()("data,d", po::value(&data)->required(), "CSV with c1..cN and rating (e.g. mturk-train.csv)")(
        "model,m", po::value(&model_path), "model file (default: models/default)")(
        "json", "print one JSON object {n, r, mae, mse, baseline_mae, baseline_mse}");
    po::variables_map vm;
    if (!parse_options(args, "tessera palette eval --data CSV [--model M] [--json]", desc, {}, vm)) return 0;
    const auto rows = read_palette_csv(data, true);
    if (rows.empty()) throw Error("no palettes to evaluate", {data});
    const Model m = load(model_path);
    std::vector<double> pred, actual;
    for (const auto& row : rows) {
        pred.push_back(m.rate(row.palette));
        actual.push_back(row.rating);
    }
    const Evaluation e = evaluate(pred, actual, m.train_mean);
    if (vm.count("json"))
        std::cout << "{\"n\": " << e.n << ", \"r\": " << json_number(e.r) << ", \"mae\": " << json_number(e.mae) << ", \"mse\": " << json_number(e.mse)
                  << ", \"baseline_mae\": " << json_number(e.baseline_mae) << ", \"baseline_mse\": " << json_number(e.baseline_mse) << "}\n";
    else
        std::cout << "n " << e.n << "\nr " << json_number(e.r) << "\nmae " << json_number(e.mae) << " (baseline " << json_number(e.baseline_mae)
                  << ")\nmse " << json_number(e.mse) << " (baseline " << json_number(e.baseline_mse) << ")\n";
    return 0;
}

int train(const Args& args) {
    po::options_description desc("Options");
    std::vector<std::string> data, hue_data;
    std::string out;
    TrainOptions opt;
    std::uint64_t seed = opt.seed;
    std::string target = "rating";
    desc.add_options()("data,d", po::value(&data)->multitoken()->required(), "rated palettes: CSV files with c1..cN and rating")(
        "hue-data", po::value(&hue_data)->multitoken(), "extra palettes for the hue statistics only (ratings unused)")(
        "out,o", po::value(&out)->required(), "model file to write")(
        "folds", po::value(&opt.folds)->default_value(opt.folds), "cross-validation folds")(
        "nets", po::value(&opt.nets)->default_value(opt.nets), "MLPs in the ensemble (0: LASSO only)")(
        "hidden", po::value(&opt.mlp.hidden)->default_value(opt.mlp.hidden), "hidden units per MLP")(
        "epochs", po::value(&opt.mlp.epochs)->default_value(opt.mlp.epochs), "MLP training epochs")(
        "weight-decay", po::value(&opt.mlp.weight_decay)->default_value(opt.mlp.weight_decay), "MLP L2 weight decay")(
        "learning-rate", po::value(&opt.mlp.learning_rate)->default_value(opt.mlp.learning_rate),
        "MLP initial learning rate (Adam, annealed to 0)")(
        "target", po::value(&target)->default_value(target),
        "what the learners fit: rating, or user_normalized mapped to the rating scale")(
        "seed", po::value(&seed)->default_value(seed), "random seed (folds, MLP initialisation and batches)")(
        "jobs,j", po::value(&opt.jobs)->default_value(opt.jobs), "threads for the cross-validation folds")(
        "quiet,q", "no progress on stderr")("json", "print the cross-validated figures as one JSON object");
    po::variables_map vm;
    if (!parse_options(args, "tessera palette train --data CSV... --out MODEL [OPTIONS]", desc, {}, vm)) return 0;
    if (opt.folds < 2) throw Error("--folds must be at least 2");
    if (opt.nets < 0 || opt.mlp.hidden < 1 || opt.nets * opt.mlp.hidden > kMaxHidden || opt.mlp.epochs < 1 ||
        !(opt.mlp.learning_rate > 0) || !(opt.mlp.weight_decay >= 0))
        throw Error("--nets >= 0, --hidden 1.." + std::to_string(kMaxHidden) + " (nets x hidden <= " + std::to_string(kMaxHidden) + ")" +
                    ", --epochs >= 1, --learning-rate > 0, --weight-decay >= 0");
    if (target != "rating" && target != "user_normalized") throw Error("--target is rating or user_normalized");
    opt.user_normalized_target = target == "user_normalized";
    opt.seed = seed;
    std::vector<PaletteRow> rows;
    std::string description;
    for (const auto& f : data) {
        const auto r = read_palette_csv(f, true);
        rows.insert(rows.end(), r.begin(), r.end());
        description += (description.empty() ? "" : " ") + std::filesystem::path(f).filename().string();
    }
    std::vector<Palette> hue_palettes;
    if (!hue_data.empty()) {
        description += " hue:";
        for (const auto& f : hue_data) {
            for (const auto& r : read_palette_csv(f, false)) hue_palettes.push_back(r.palette);
            description += " " + std::filesystem::path(f).filename().string();
        }
    }
    opt.data_description = description;
    const bool show = !vm.count("quiet") && isatty(STDERR_FILENO);
    const Progress progress = [show](const std::string& s) {
        if (show) std::cerr << "tessera palette train: " << s << std::endl;
    };
    TrainReport rep;
    const Model m = train_model(rows, hue_palettes, opt, progress, &rep);
    save_model(m, out);
    if (vm.count("json")) {
        std::cout << "{\"n\": " << rows.size() << ", \"folds\": " << opt.folds << ", \"lambda\": " << json_number(rep.lambda)
                  << ", \"blend\": " << json_number(rep.blend) << ", \"cv_r\": " << json_number(rep.chosen.r) << ", \"cv_mae\": "
                  << json_number(rep.chosen.mae) << ", \"cv_mse\": " << json_number(rep.chosen.mse) << ", \"lasso_cv_r\": " << json_number(rep.lasso.r)
                  << ", \"mlp_cv_r\": " << json_number(rep.mlp.r) << ", \"seconds\": " << json_number(rep.seconds) << "}\n";
    } else {
        std::cout << opt.folds << "-fold cross-validation on " << rows.size() << " palettes\n"
                  << "  LASSO (lambda " << json_number(rep.lambda) << "): r " << json_number(rep.lasso.r) << ", MAE " << json_number(rep.lasso.mae)
                  << ", MSE " << json_number(rep.lasso.mse) << "\n";
        if (opt.nets > 0)
            std::cout << "  MLP ensemble (" << opt.nets << " x " << opt.mlp.hidden << " hidden): r " << json_number(rep.mlp.r)
                      << ", MAE " << json_number(rep.mlp.mae) << ", MSE " << json_number(rep.mlp.mse) << "\n";
        std::cout << "  chosen blend (LASSO weight " << json_number(rep.blend) << "): r " << json_number(rep.chosen.r) << ", MAE "
                  << json_number(rep.chosen.mae) << ", MSE " << json_number(rep.chosen.mse) << "\n"
                  << "wrote " << out << " in " << json_number(rep.seconds) << " s\n";
    }
    return 0;
}

}  // namespace

int palette_command(const Args& args) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
        (args.empty() ? std::cerr : std::cout) << kUsage;
        return args.empty() ? 2 : 0;
    }
    const std::string verb = args[0];
    const Args rest(args.begin() + 1, args.end());
    if (verb == "rate") return rate(rest);
    if (verb == "eval") return eval(rest);
    if (verb == "train") return train(rest);
    if (verb == "suggest" || verb == "reorder" || verb == "customize")
        throw Error("tessera palette " + verb + ": not implemented yet (available: rate, eval, train)");
    throw Error("tessera palette: unknown verb '" + verb + "' (see tessera palette --help)");
}

}  // namespace tessera::cli
