// Alignment tolerance on the example job's images (examples/images, 88x88 grey) and on the
// shared test images (grey and colour), for the plain arrangement (optimised and not) and the tolerant one
// (arrangement.hpp): the tolerance in dots at several dots per subpixel, the aligned
// correlations, the covers' MSSIM and how far each stack stands above the other secrets and
// the covers.
// Usage: bench_alignment_bench [SHARED_DIR]
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <string>

#include "evcs/magic_sheet.hpp"
#include "evcs/quality.hpp"
#include "job/image_input.hpp"

using namespace tessera::evcs;

static std::string shared = TESSERA_SOURCE_DIR "/../shared/images/";

static cv::Mat load(const std::string& path, cv::Size size) {
    cv::Mat f = tessera::job::read_input_image(path, false, {});
    if (size.width > 0) cv::resize(f, f, size, 0, 0, cv::INTER_AREA);
    return f;
}

// An input's tone as the stacks are compared with it (luma for colour).
static cv::Mat1f tone(const cv::Mat& m) {
    if (m.channels() == 1) return m;
    cv::Mat1f g;
    cv::cvtColor(m, g, cv::COLOR_RGB2GRAY);
    return g;
}

static void run(const char* title, MagicSheetInputs base) {
    for (const auto& [arrangement, optimise] :
         {std::pair{Arrangement::plain, true}, std::pair{Arrangement::plain, false}, std::pair{Arrangement::tolerant, false}}) {
        base.arrangement = arrangement;
        const MagicSheetSet set = make_magic_sheets(base, optimise, {}, tessera::Rng(2026));
        const auto& figs = set.report.optimised.empty() ? set.report.unoptimised : set.report.optimised;
        std::printf("%s, %s%s: MSSIM", title, name_of(kArrangementNames, arrangement), optimise ? " optimised" : "");
        for (const SheetFigures& f : figs) std::printf(" %.3f", f.mssim);
        std::printf("; blurred stack correlation");
        for (double c : set.report.stack_secret_correlation) std::printf(" %.3f", c);
        // Recognisability: each blurred stack against the other secrets and every cover.
        std::printf("; best other secret or cover");
        for (std::size_t i = 0; i < set.alignment.size(); ++i) {
            const SheetPlanes stack = stacked(set.sheets[0], set.sheets[i + 1]);
            const SheetRows rows = [&](int y0, int y1) {
                if (stack.size() == 1) return sheet_tone(stack[0].rowRange(y0, y1));
                return cv::Mat1f(0.299f * sheet_tone(stack[0].rowRange(y0, y1)) + 0.587f * sheet_tone(stack[1].rowRange(y0, y1)) +
                                 0.114f * sheet_tone(stack[2].rowRange(y0, y1)));
            };
            const int w = stack[0].cols, h = stack[0].rows;
            double best = blurred_correlation(rows, w, h, tone(base.common));
            for (std::size_t j = 0; j < base.covers.size(); ++j) {
                best = std::max(best, blurred_correlation(rows, w, h, tone(base.covers[j])));
                if (j != i) best = std::max(best, blurred_correlation(rows, w, h, tone(base.secrets[j])));
            }
            std::printf(" %.3f", best);
        }
        std::printf("\n");
        for (std::size_t i = 0; i < set.alignment.size(); ++i) {
            std::printf("  stack %zu: dot correlation aligned %.3f; tolerance (dots) at k =", i + 1,
                        set.alignment[i].correlation(0, 0, 1));
            for (int k : {1, 2, 4, 8, 12, 16, 24, 96}) std::printf(" %d: %d", k, set.alignment[i].tolerance_dots(k));
            const int k = 24;
            std::printf("\n    at k = 24, correlation at 1/2 and 1 subpixel: x %.3f %.3f, diagonal %.3f %.3f\n",
                        set.alignment[i].correlation(k / 2, 0, k), set.alignment[i].correlation(k, 0, k),
                        set.alignment[i].correlation(k / 2, k / 2, k), set.alignment[i].correlation(k, k, k));
        }
    }
}

int main(int argc, char** argv) {
    if (argc > 1) shared = std::string(argv[1]) + "/images/";
    const std::string ex = TESSERA_SOURCE_DIR "/examples/images/";
    MagicSheetInputs in;
    in.mode = SheetMode::gray;
    in.common = load(ex + "sun.png", {});
    in.covers = {load(ex + "waves.png", {}), load(ex + "tiles.png", {})};
    in.secrets = {load(ex + "secret-key.png", {}), load(ex + "secret-open.png", {})};
    run("example 88x88 grey", in);
    const cv::Size s(256, 256);
    in.common = load(shared + "camera.png", s);
    in.covers = {load(shared + "moon.png", s), load(shared + "astronaut.png", s)};
    in.secrets = {load(shared + "text.png", s), load(shared + "horse.png", s)};
    run("shared 256x256 grey", in);
    in.mode = SheetMode::color;
    auto rgb = [&](const char* name) { return tessera::job::read_input_image(shared + name, true, {}); };
    in.common = rgb("chelsea.png");
    cv::resize(in.common, in.common, s, 0, 0, cv::INTER_AREA);
    cv::Mat coffee = rgb("coffee.png"), astronaut = rgb("astronaut.png"), horse, text;
    cv::resize(coffee, coffee, s, 0, 0, cv::INTER_AREA);
    cv::resize(astronaut, astronaut, s, 0, 0, cv::INTER_AREA);
    cv::cvtColor(load(shared + "horse.png", s), horse, cv::COLOR_GRAY2RGB);
    cv::cvtColor(load(shared + "text.png", s), text, cv::COLOR_GRAY2RGB);
    in.covers = {coffee, astronaut};
    in.secrets = {horse, text};
    run("shared 256x256 colour", in);
}
