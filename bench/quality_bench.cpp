// Layout quality against issue 9's targets: rho = d_min / d_max per class and for the
// union, and coverage (summed proxy area / tile area), averaged over seeds.
// Targets: one isotropic class rho >= 0.75, coverage >= 0.50; every class of a 3-class tile
// rho >= 0.60, union rho >= 0.70, coverage >= 0.45; mixed sizes 1:3 the same class bars.
// spread = "relaxed" (relax.hpp) target: one isotropic class rho >= 0.85.
// Usage: bench_quality_bench [seeds]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sampler/analysis.hpp"
#include "sampler/sampler.hpp"

using namespace tessera::sampler;

static void run(const char* name, const Repeat& r, const std::vector<ClassParams>& classes, int seeds,
                int relax_rounds = 0, const FlowField* flow = nullptr) {
    std::vector<double> class_rho(classes.size(), 0), class_min(classes.size(), 1e9);
    double union_rho = 0, low = 0, coverage = 0, count = 0, share_error = 0;  // worst |share / wanted - 1|
    double total_ratio = 0;
    for (const auto& c : classes) total_ratio += c.ratio;
    for (int s = 0; s < seeds; ++s) {
        tessera::Rng rng(100 + s);
        Options o;
        o.relax_rounds = relax_rounds;
        o.flow = flow;
        const auto samples = sample(r, classes, rng, o);
        const Analysis a = analyze_samples(with_proxies(samples, classes), r, 8);
        union_rho += a.all.rho / seeds, low += a.all.low_frequency_ratio / seeds, coverage += a.all.coverage / seeds, count += double(samples.size()) / seeds;
        for (std::size_t c = 0; c < classes.size(); ++c) {
            class_rho[c] += a.classes[c].rho / seeds;
            class_min[c] = std::min(class_min[c], a.classes[c].rho);
            const double share = double(a.classes[c].count) / samples.size(), wanted = classes[c].ratio / total_ratio;
            share_error = std::max(share_error, std::abs(share / wanted - 1));
        }
    }
    std::printf("%-44s n %7.0f  union rho %.3f  low power %.3f  coverage %.3f  class rho", name, count, union_rho, low,
                coverage);
    for (std::size_t c = 0; c < classes.size(); ++c) std::printf(" %.3f (min %.3f)", class_rho[c], class_min[c]);
    std::printf("  share error %.3f\n", share_error);
}

static ClassParams circle(double r, double ratio = 1) {
    ClassParams c;
    c.a = c.b = r, c.ratio = ratio;
    return c;
}

int main(int argc, char** argv) {
    const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    const Repeat tile = straight_repeat(100, 100);
    run("1 isotropic class (r = 1 mm)", tile, {circle(1)}, seeds);
    for (const int rounds : {2, 4, 8}) {
        const std::string name = "  relaxed, " + std::to_string(rounds) + " rounds";
        run(name.c_str(), tile, {circle(1)}, seeds, rounds);
    }
    run("3 classes, equal sizes (r = 1 mm), 1:1:1", tile, {circle(1), circle(1), circle(1)}, seeds);
    run("  relaxed, 8 rounds", tile, {circle(1), circle(1), circle(1)}, seeds, 8);
    run("mixed sizes 1:3 (r = 0.6, 1.8 mm), 1:1", tile, {circle(0.6), circle(1.8)}, seeds);
    run("mixed sizes 1:3, 3 classes (0.6, 1.2, 1.8)", tile, {circle(0.6), circle(1.2), circle(1.8)}, seeds);
    // Motifs of 1:10 sizes, 100 small to each big one (about 83 k samples): the union's
    // low power is mostly the big motifs' (each displaces about 30 small ones).
    run("mixed sizes 1:10 (r = 0.1, 1 mm), 100:1", tile, {circle(0.1, 100), circle(1)}, seeds);
    std::vector<ClassParams> aniso;
    for (int i = 0; i < 3; ++i) {
        ClassParams c;
        c.a = 1.6 + 0.4 * i, c.b = 0.8, c.orientation = Orientation::Random;
        aniso.push_back(c);
    }
    run("3 anisotropic classes (ellipses, random)", tile, aniso, seeds);
    run("  relaxed, 8 rounds", tile, aniso, seeds, 8);
    // bench_sampler_bench's speed case: 6 classes of aspect 2 to 3.25 along a flow.
    std::vector<ClassParams> six;
    for (int i = 0; i < 6; ++i) {
        ClassParams c;
        c.a = 1.6 + 0.2 * i, c.b = 0.8, c.ratio = 1 + i % 3, c.orientation = Orientation::Flow;
        six.push_back(c);
    }
    const FlowField flow({{{{0, 30}, {50, 10}, {100, 30}}}, {{{20, 80}, {90, 60}}}}, 1 / 25.0, tile);
    run("6 anisotropic classes with flow", tile, six, seeds, 0, &flow);
    return 0;
}
