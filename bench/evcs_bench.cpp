// Magic Sheet timing and quality on the shared test images (thesis Tables 5.2-5.4 sizes):
// 512x512 grey, 600x375 colour, 200x200 binary; encoding alone and with optimisation, with
// both halftoning methods, and the optimiser on one thread for comparison.
// Usage: bench_evcs_bench [SHARED_DIR] [THREADS]
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <string>

#include "evcs/magic_sheet.hpp"
#include "job/image_input.hpp"

using namespace tessera::evcs;

static std::string shared = TESSERA_SOURCE_DIR "/../shared";

static cv::Mat load(const std::string& name, cv::Size size) {
    const cv::Mat m = tessera::job::read_input_image(shared + "/images/" + name, {});
    cv::Mat f;
    cv::resize(m, f, size, 0, 0, cv::INTER_AREA);
    return f;
}

static void run(const char* title, SheetMode mode, cv::Size size, const char* common, const char* c1, const char* c2,
                const char* s1, const char* s2, int threads, Halftone halftone = Halftone::ostromoukhov) {
    MagicSheetInputs in;
    in.mode = mode;
    in.halftone = halftone;
    in.common = load(common, size);
    in.covers = {load(c1, size), load(c2, size)};
    in.secrets = {load(s1, size), load(s2, size)};
    OptimiseOptions opt;
    opt.threads = threads;
    tessera::Rng rng(1);
    // Best of 3 for every figure: the machine is shared, and the minimum is the least disturbed.
    double encode = 1e9, optimise = 1e9, one_thread = 1e9;
    MagicSheetSet set;
    for (int r = 0; r < 3; ++r) {
        encode = std::min(encode, make_magic_sheets(in, false, opt, rng).report.encode_seconds);
        set = make_magic_sheets(in, true, opt, rng);
        optimise = std::min(optimise, set.report.optimise_seconds);
        OptimiseOptions single = opt;
        single.threads = 1;
        one_thread = std::min(one_thread, make_magic_sheets(in, true, single, rng).report.optimise_seconds);
    }
    const MagicSheetReport& rep = set.report;
    std::printf("%s %dx%d%s: encode %.3f s, optimise %.3f s (on 1 thread %.3f s), encode + optimise = %.1fx encode\n",
                title, size.width, size.height, halftone == Halftone::zhou_fang ? " (Zhou-Fang)" : "", encode, optimise,
                one_thread, (encode + optimise) / encode);
    const char* names[] = {"Sc", "S1", "S2"};
    for (std::size_t k = 0; k < rep.unoptimised.size(); ++k)
        std::printf("  %s MSSIM %.3f -> %.3f (%+.3f)  PSNR %.2f -> %.2f dB\n", names[k], rep.unoptimised[k].mssim,
                    rep.optimised[k].mssim, rep.optimised[k].mssim - rep.unoptimised[k].mssim,
                    rep.unoptimised[k].psnr_db, rep.optimised[k].psnr_db);
    std::printf("  leakage %.4f -> %.4f bits/block; stack/secret correlation %.3f %.3f\n", rep.leakage_unoptimised,
                rep.leakage_optimised, rep.stack_secret_correlation[0], rep.stack_secret_correlation[1]);
}

int main(int argc, char** argv) {
    if (argc > 1) shared = argv[1];
    const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
    run("grey", SheetMode::gray, {512, 512}, "camera.png", "moon.png", "astronaut.png", "text.png", "horse.png",
        threads);
    run("colour", SheetMode::color, {600, 375}, "coffee.png", "chelsea.png", "astronaut.png", "horse.png", "text.png",
        threads);
    run("grey", SheetMode::gray, {512, 512}, "camera.png", "moon.png", "astronaut.png", "text.png", "horse.png",
        threads, Halftone::zhou_fang);
    run("colour", SheetMode::color, {600, 375}, "coffee.png", "chelsea.png", "astronaut.png", "horse.png", "text.png",
        threads, Halftone::zhou_fang);
    run("binary", SheetMode::binary, {200, 200}, "text.png", "page.png", "horse.png", "camera.png", "astronaut.png",
        threads);
}
