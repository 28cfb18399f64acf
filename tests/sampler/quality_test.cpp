// Issue 9's quality bars, measured as `tessera analyze` does (rho = d_min / d_max on the
// repeat's lattice, coverage = proxy area / tile area): one isotropic class rho >= 0.75
// and coverage >= 0.50; every class of a 3-class tile rho >= 0.60, union rho >= 0.70,
// coverage >= 0.45; mixed sizes 1:3 the same class and coverage bars.
#include <catch2/catch.hpp>

#include <string>

#include "sampler/analysis.hpp"
#include "sampler/sampler.hpp"

using namespace tessera::sampler;

namespace {

ClassParams circle(double r) {
    ClassParams c;
    c.a = c.b = r;
    return c;
}

Analysis run(const Repeat& r, const std::vector<ClassParams>& classes, std::uint64_t seed) {
    tessera::Rng rng(seed);
    return analyze_samples(with_proxies(sample(r, classes, rng), classes), r, 8);
}

}  // namespace

TEST_CASE("layouts reach issue 9's spacing and coverage bars under every repeat", "[sampler][quality]") {
    // A mirror repeat loses a little coverage along its edges (an element there keeps its
    // class's spacing from its own reflection): its bars hold from a tile of 150 x 150 mm.
    for (const char* kind : {"straight", "half-drop", "mirror"}) {
        const bool mirror = std::string(kind) == "mirror";
        const Repeat r = make_repeat({kind}, mirror ? 150 : 90, mirror ? 150 : 80);
        INFO(kind);
        for (std::uint64_t seed : {1, 2}) {
            const Analysis one = run(r, {circle(1)}, seed);
            CHECK(one.all.rho >= 0.75);
            CHECK(one.all.coverage >= 0.50);

            const Analysis three = run(r, {circle(1), circle(1), circle(1)}, seed);
            CHECK(three.all.rho >= 0.70);
            CHECK(three.all.coverage >= 0.45);
            for (const auto& c : three.classes) CHECK(c.rho >= 0.60);

            const Analysis mixed = run(r, {circle(0.6), circle(1.8)}, seed);
            CHECK(mixed.all.coverage >= 0.45);
            for (const auto& c : mixed.classes) CHECK(c.rho >= 0.60);
            CHECK(mixed.overlapping_pairs == 0);
        }
    }
}

TEST_CASE("trials within 1.15 radii pack one class of circles denser than within 1.25", "[sampler][quality]") {
    // 100 x 100 mm, seeds 100-119: R = 1.25 gave coverage 0.570-0.582 and rho 0.793-0.801,
    // R = 1.15 gives 0.591-0.603 and 0.807-0.815 (the bars lie between the two).
    const Repeat r = straight_repeat(100, 100);
    for (std::uint64_t seed = 100; seed < 105; ++seed) {
        const Analysis one = run(r, {circle(1)}, seed);
        INFO("seed " << seed << ": coverage " << one.all.coverage << ", rho " << one.all.rho);
        CHECK(one.all.coverage >= 0.586);
        CHECK(one.all.rho >= 0.804);
    }
}
