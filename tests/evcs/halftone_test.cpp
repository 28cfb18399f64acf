#include "evcs/halftone.hpp"

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "evcs/ostromoukhov_table.hpp"
#include "support.hpp"

using namespace tessera::evcs;

TEST_CASE("Ostromoukhov table mirrors around mid-grey and has positive divisors") {
    for (int level = 0; level < 256; ++level) {
        const DiffusionWeights w = ostromoukhov_weights(level);
        const DiffusionWeights m = ostromoukhov_weights(255 - level);
        CHECK(w.right == m.right);
        CHECK(w.down == m.down);
        CHECK(w.right + w.down_behind + w.down > 0);
    }
    // Rows quoted in the paper's table (level 0, the "3 2 1" row at level 22, the last row).
    CHECK(ostromoukhov_weights(0).right == 13);
    CHECK(ostromoukhov_weights(22).down_behind == 2);
    CHECK(ostromoukhov_weights(127).right == 4);
}

TEST_CASE("halftoning keeps the mean tone of flat greys and is binary") {
    for (float g : {0.0f, 0.1f, 0.25f, 0.5f, 0.73f, 1.0f}) {
        cv::Mat1f flat(64, 64, g);
        const cv::Mat1b h = halftone_ostromoukhov(flat);
        double whites = 0;
        for (int y = 0; y < h.rows; ++y)
            for (int x = 0; x < h.cols; ++x) {
                REQUIRE(h(y, x) <= 1);
                whites += h(y, x);
            }
        CHECK(whites / h.total() == Approx(g).margin(0.01));
    }
}

TEST_CASE("halftone of a photograph matches its blurred tone") {
    cv::Mat grey = cv::imread((test::shared_dir() / "images/camera.png").string(), cv::IMREAD_GRAYSCALE);
    REQUIRE(!grey.empty());
    cv::resize(grey, grey, {128, 128}, 0, 0, cv::INTER_AREA);
    cv::Mat1f g;
    grey.convertTo(g, CV_32F, 1.0 / 255);
    cv::Mat1f h;
    halftone_ostromoukhov(g).convertTo(h, CV_32F);
    cv::Mat1f bg, bh;
    cv::GaussianBlur(g, bg, {9, 9}, 2.0);
    cv::GaussianBlur(h, bh, {9, 9}, 2.0);
    CHECK(cv::norm(bg - bh, cv::NORM_L2) / std::sqrt(double(g.total())) < 0.08);
}

TEST_CASE("Zhou-Fang weights and strengths interpolate to the authors' table") {
    // Levels between the key levels, as tabulated in the authors' implementation (TMED).
    struct Row {
        int level;
        double right, down_behind, down;
    };
    for (const Row& r : {Row{5, 0.606570, 0.037983, 0.355447}, Row{16, 0.502780, 0.273538, 0.223682},
                         Row{27, 0.470479, 0.312673, 0.216847}, Row{50, 0.410459, 0.424631, 0.164909},
                         Row{68, 0.374446, 0.485318, 0.140236}, Row{90, 0.349914, 0.355039, 0.295048},
                         Row{120, 0.343785, 0.369475, 0.286741}}) {
        INFO("level " << r.level);
        const ZhouFangLevel z = zhou_fang_level(r.level);
        CHECK(z.right == Approx(r.right).margin(2e-6));
        CHECK(z.down_behind == Approx(r.down_behind).margin(2e-6));
        CHECK(z.down == Approx(r.down).margin(2e-6));
        CHECK(zhou_fang_level(255 - r.level).right == Approx(z.right));
    }
    // Strengths (TMED stores them as whole percent, truncated).
    for (auto [level, percent] : {std::pair{10, 7}, {72, 75}, {83, 100}, {90, 58}, {100, 40}, {110, 75}, {120, 90}})
        CHECK(static_cast<int>(zhou_fang_level(level).strength * 100 + 1e-9) == percent);
}

TEST_CASE("Zhou-Fang halftoning keeps flat tones and follows its seed") {
    for (float g : {0.1f, 0.33f, 0.5f, 0.8f}) {
        tessera::Rng rng(3);
        const cv::Mat1b h = halftone_zhou_fang(cv::Mat1f(64, 64, g), rng);
        CHECK(cv::sum(h)[0] / h.total() == Approx(g).margin(0.01));
    }
    tessera::Rng a(1), b(1), c(2);
    const cv::Mat1f grey(40, 40, 0.42f);
    CHECK(cv::countNonZero(halftone_zhou_fang(grey, a) != halftone_zhou_fang(grey, b)) == 0);
    tessera::Rng d(1);
    CHECK(cv::countNonZero(halftone_zhou_fang(grey, d) != halftone_zhou_fang(grey, c)) > 0);
}
