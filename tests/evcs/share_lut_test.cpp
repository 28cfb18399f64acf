#include "evcs/share_lut.hpp"

#include <catch2/catch.hpp>

using namespace tessera::evcs;

TEST_CASE("every combination of cover and secret colours has a valid block (thesis Fig. 5.2)") {
    const ShareLut& lut = share_lut();
    CHECK(lut.blocks(true).size() == 6);   // C(4,2)
    CHECK(lut.blocks(false).size() == 4);  // C(4,1)
    for (bool cw : {false, true})
        for (Pattern c : lut.blocks(cw))
            for (bool sw : {false, true})
                for (bool secret : {false, true}) {
                    const auto& options = lut.partners(c, sw, secret);
                    REQUIRE(!options.empty());
                    for (Pattern s : options) CHECK(obeys_lut(s, c, sw, cw, secret));
                }
}

TEST_CASE("stacked secret-white blocks are lighter than every stacked secret-black block") {
    const ShareLut& lut = share_lut();
    int lightest_black = 0, darkest_white = 4;
    for (bool cw : {false, true})
        for (Pattern c : lut.blocks(cw))
            for (bool sw : {false, true})
                for (bool secret : {false, true})
                    for (Pattern s : lut.partners(c, sw, secret)) {
                        const int w = white_count(stack(s, c));
                        if (secret)
                            darkest_white = std::min(darkest_white, w);
                        else
                            lightest_black = std::max(lightest_black, w);
                    }
    CHECK(darkest_white > lightest_black);
}

TEST_CASE("a single share reveals nothing: each block is equally likely whatever the secret") {
    // For a uniform common block, count how often each share block occurs per secret colour.
    const ShareLut& lut = share_lut();
    for (bool cw : {false, true})
        for (bool sw : {false, true}) {
            std::array<std::array<double, 16>, 2> freq{};
            for (bool secret : {false, true})
                for (Pattern c : lut.blocks(cw)) {
                    const auto& options = lut.partners(c, sw, secret);
                    for (Pattern s : options) freq[secret][s] += 1.0 / options.size() / lut.blocks(cw).size();
                }
            for (int p = 0; p < 16; ++p) CHECK(freq[0][p] == Approx(freq[1][p]));
        }
}
