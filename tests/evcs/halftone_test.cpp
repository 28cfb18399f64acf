#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "evcs/halftone.hpp"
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
