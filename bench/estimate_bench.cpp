// The job budget's memory estimates (src/job/estimate.hpp) against measured peaks: Magic Sheet
// sets and tiles of a few sizes, each run as a child `tessera run` (its peak resident set from
// wait4: tessera replaces itself by tessera-render, so that is the section's whole process),
// its estimate from `tessera run --dry-run --json`. The estimates should bound the peaks from
// above, within about 1.5x. Images are the shared test images scaled, elements the garden set,
// all written to a temporary folder.
// Usage: bench_estimate_bench [magic|tile|all] [SHARED_DIR] [TESSERA]
//   (default all, ../shared beside the source tree, tessera beside this program)
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/png.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
    int status = -1;
    double peak_bytes = 0;
    std::string out;
};

// Runs argv with stdout captured, stderr discarded.
Run run(const std::vector<std::string>& args) {
    int pipe_fd[2];
    if (pipe(pipe_fd) != 0) std::exit(1);
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(pipe_fd[1], 1);
        const int null = open("/dev/null", O_WRONLY);
        dup2(null, 2);
        close(pipe_fd[0]);
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    close(pipe_fd[1]);
    Run r;
    char buf[4096];
    for (ssize_t got; (got = read(pipe_fd[0], buf, sizeof buf)) > 0;) r.out.append(buf, got);
    close(pipe_fd[0]);
    int status = 0;
    struct rusage usage {};
    wait4(pid, &status, 0, &usage);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.peak_bytes = usage.ru_maxrss * 1024.0;  // Linux: kilobytes
    return r;
}

double json_number_after(const std::string& text, const std::string& key) {
    const std::size_t at = text.find("\"" + key + "\": ");
    return at == std::string::npos ? -1 : std::atof(text.c_str() + at + key.size() + 4);
}

const double MiB = 1 << 20;

// Estimate and measured peak of one job file, printed on one line.
void measure(const std::string& tessera, const fs::path& job, const std::string& title, double& worst_low,
             double& worst_high) {
    const Run dry = run({tessera, "run", job.string(), "--dry-run", "--json", "--force"});
    const double estimate = json_number_after(dry.out, "memory_bytes");
    const Run real = run({tessera, "run", job.string(), "--quiet", "--force"});
    const double ratio = estimate / real.peak_bytes;
    std::printf("%-44s estimate %8.1f MiB  peak %8.1f MiB  estimate/peak %5.2f%s\n", title.c_str(), estimate / MiB,
                real.peak_bytes / MiB, ratio, real.status == 0 && dry.status == 0 ? "" : "  (FAILED)");
    std::fflush(stdout);
    worst_low = std::min(worst_low, ratio);
    worst_high = std::max(worst_high, ratio);
}

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

void magic(const std::string& tessera, const fs::path& shared, const fs::path& dir, double& lo, double& hi) {
    struct Case {
        const char* mode;
        int size;
        bool optimize;
    };
    const Case cases[] = {{"gray", 256, false},  {"gray", 1024, false}, {"gray", 2048, false}, {"color", 256, false},
                          {"color", 512, false}, {"color", 1024, false}, {"color", 2048, false}, {"gray", 128, true},  {"gray", 256, true},
                          {"color", 128, true},  {"color", 256, true}};
    for (const Case& c : cases) {
        const bool color = std::string(c.mode) == "color";
        const char* names[] = {color ? "coffee" : "camera", color ? "chelsea" : "moon", "astronaut",
                               color ? "horse" : "text", color ? "text" : "horse"};
        for (const char* n : names) {
            tessera::Image in = tessera::read_png(shared / "images" / (std::string(n) + ".png"));
            tessera::Image out(c.size, c.size, 4);
            cv::resize(cv::Mat(in.height, in.width, CV_8UC4, in.pixels.data()), cv::Mat(c.size, c.size, CV_8UC4, out.pixels.data()),
                       {c.size, c.size}, 0, 0, in.width < c.size ? cv::INTER_CUBIC : cv::INTER_AREA);
            tessera::write_png(dir / (std::string(n) + "-" + std::to_string(c.size) + ".png"), out);
        }
        auto image = [&](int i) { return "\"" + std::string(names[i]) + "-" + std::to_string(c.size) + ".png\""; };
        std::ostringstream job;
        job << "version = 1\noutput_dir = \"out\"\nseed = 1\n\n[[magic_sheet]]\nname = \"m\"\ncommon = " << image(0)
            << "\nshares = [" << image(1) << ", " << image(2) << "]\nsecrets = [" << image(3) << ", " << image(4)
            << "]\nmode = \"" << c.mode << "\"\noptimize = " << (c.optimize ? "true" : "false")
            << "\ndots_per_subpixel = 1\n";
        write(dir / "magic.toml", job.str());
        char title[96];
        std::snprintf(title, sizeof title, "magic sheet %s %dx%d%s", c.mode, c.size, c.size,
                      c.optimize ? " optimised" : "");
        measure(tessera, dir / "magic.toml", title, lo, hi);
    }
}

void tile(const std::string& tessera, const fs::path& dir, double& lo, double& hi) {
    struct Case {
        int side_mm;
        double element_mm;
        const char* formats;
    };
    // Layout-only runs (the sampler and the samples CSV), then drawn ones (PDF and PNG).
    const Case cases[] = {{1000, 4, "[]"},           {2000, 4, "[]"},           {4000, 4, "[]"},
                          {400, 10, "[\"pdf\", \"png\"]"}, {800, 10, "[\"pdf\", \"png\"]"}, {1600, 10, "[\"pdf\"]"}};
    for (const Case& c : cases) {
        std::ostringstream job;
        job << "version = 1\noutput_dir = \"out\"\nseed = 1\n\n[[tile]]\nname = \"t\"\nsize_mm = [" << c.side_mm << ", "
            << c.side_mm << "]\ndpi = 100\nrepeat = \"straight\"\nformats = " << c.formats
            << "\nexport_samples = true\n";
        const char* classes[][2] = {{"sunflower", "circle"}, {"tulip", "auto"}, {"leaf", "ellipse"}, {"ladybug", "circle"}};
        for (const auto& cl : classes)
            job << "\n[[tile.class]]\nelement = \"" << TESSERA_SOURCE_DIR "/elements/garden/" << cl[0]
                << ".svg\"\nsize_mm = " << c.element_mm << "\nratio = 1\nproxy = \"" << cl[1]
                << "\"\norientation = \"random\"\n";
        write(dir / "tile.toml", job.str());
        char title[96];
        std::snprintf(title, sizeof title, "tile %d mm, %g mm elements, formats %s", c.side_mm, c.element_mm, c.formats);
        measure(tessera, dir / "tile.toml", title, lo, hi);
        std::size_t rows = 0;  // the header and the comment line are not samples
        std::ifstream csv(dir / "out" / "t.samples.csv");
        for (std::string line; std::getline(csv, line);) rows += !line.empty() && line[0] != '#' && line[0] != 'x';
        std::printf("%44s %zu samples placed\n", "", rows);
    }
}

}  // namespace

int main(int argc, char** argv) {
    const std::string what = argc > 1 ? argv[1] : "all";
    const fs::path shared = argc > 2 ? fs::path(argv[2]) : fs::path(TESSERA_SOURCE_DIR "/../shared");
    const std::string tessera =
        argc > 3 ? argv[3] : (fs::absolute(fs::path(argv[0])).parent_path() / "tessera").string();
    const fs::path dir = fs::temp_directory_path() / ("tessera-estimate-bench-" + std::to_string(getpid()));
    fs::create_directories(dir);
    double lo = 1e9, hi = 0;
    if (what == "magic" || what == "all") magic(tessera, shared, dir, lo, hi);
    if (what == "tile" || what == "all") tile(tessera, dir, lo, hi);
    std::printf("estimate/peak from %.2f to %.2f (a bound within 1.5x: from 1.00 to 1.50)\n", lo, hi);
    fs::remove_all(dir);
}
