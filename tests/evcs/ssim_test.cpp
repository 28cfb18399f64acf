#include "evcs/ssim.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "support.hpp"

using namespace tessera::evcs;

TEST_CASE("MSSIM and PSNR match the scikit-image reference") {
    const auto dir = test::shared_dir() / "reference/ssim";
    std::ifstream csv(dir / "expected.csv");
    REQUIRE(csv);
    std::string line;
    std::getline(csv, line);  // header
    int rows = 0;
    while (std::getline(csv, line)) {
        std::stringstream s(line);
        std::string ref, test_name, mssim_text, psnr_text;
        std::getline(s, ref, ',');
        std::getline(s, test_name, ',');
        std::getline(s, mssim_text, ',');
        std::getline(s, psnr_text, ',');
        const cv::Mat a = cv::imread((dir / ref).string(), cv::IMREAD_GRAYSCALE);
        const cv::Mat b = cv::imread((dir / test_name).string(), cv::IMREAD_GRAYSCALE);
        REQUIRE(!a.empty());
        REQUIRE(!b.empty());
        INFO(test_name);
        CHECK(mssim(a, b, 255) == Approx(std::stod(mssim_text)).margin(1e-4));
        CHECK(psnr(a, b, 255) == Approx(std::stod(psnr_text)).margin(1e-3));
        ++rows;
    }
    CHECK(rows == 4);
}

TEST_CASE("MSSIM of an image with itself is 1") {
    cv::Mat1b a(32, 32);
    cv::randu(a, 0, 255);
    CHECK(mssim(a, a, 255) == Approx(1.0));
}
