// Runs killed at 22 random moments (SIGKILL, seeded) and interrupted (SIGTERM, SIGINT): every
// file left is whole (equal to an uninterrupted run's), a killed run's temporaries are gone once
// the next run has started, and the run that completes writes exactly the uninterrupted run's bytes.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <random>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

#include "support.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace {

std::string twemoji(const char* name) { return (test::shared_dir() / "elements/twemoji" / name).string(); }

std::string job_text() {
    std::string j = "version = 1\nseed = 5\n";
    for (const char* name : {"first", "second", "third"})
        j += std::string("\n[[tile]]\nname = \"") + name + "\"\nsize_mm = [160, 120]\ndpi = 150\n"
             "formats = [\"pdf\", \"svg\", \"png\", \"tiff\"]\nexport_samples = true\n"
             "[[tile.class]]\nelement = \"" + twemoji("leaf.svg") + "\"\nsize_mm = 7\n"
             "[[tile.class]]\nelement = \"" + twemoji("tulip.svg") + "\"\nsize_mm = 5\nratio = 2\n";
    return j;
}

pid_t start(const fs::path& job, const fs::path& out) {
    const std::string bin = std::getenv("TESSERA_BIN");
    std::vector<std::string> args = {bin, "run", job.string(), "--out", out.string(), "--quiet", "--jobs", "2"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    REQUIRE(posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), environ) == 0);
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

int wait_for(pid_t pid) {
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    return status;
}

// Temporaries (FILE.tessera-tmp-PID-N) below dir; of pid only, when given.
std::vector<std::string> temporaries(const fs::path& dir, pid_t pid = 0) {
    const std::string mark = ".tessera-tmp-" + (pid ? std::to_string(pid) + "-" : "");
    std::vector<std::string> t;
    for (const auto& f : test::list_files(dir))
        if (f.find(mark) != std::string::npos) t.push_back(f);
    return t;
}

}  // namespace

TEST_CASE("runs killed at random moments leave only whole files and resume to identical bytes", "[job][kill]") {
    test::TempDir dir;
    const fs::path job = dir.path / "job.toml";
    test::write_file(job, job_text());
    const auto t0 = std::chrono::steady_clock::now();
    REQUIRE(WEXITSTATUS(wait_for(start(job, dir.path / "ref"))) == 0);
    const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto ref_files = test::list_files(dir.path / "ref");
    REQUIRE(ref_files.size() == 18);  // 3 tiles x (4 formats, the preview, the samples)

    std::mt19937 rng(2026);  // the kill moments: seeded, so a failure can be replayed
    std::uniform_real_distribution<double> moment(0.0, full);
    const fs::path out = dir.path / "killed";
    int interrupted = 0, kills = 0, started_after_kill = 0;
    std::vector<pid_t> killed;  // SIGKILLed runs whose temporaries the next started run must remove
    for (int round = 0; round < 26; ++round) {
        const int sig = round % 6 != 5 ? SIGKILL : round % 12 == 5 ? SIGINT : SIGTERM;
        kills += sig == SIGKILL;
        const pid_t pid = start(job, out);
        std::this_thread::sleep_for(std::chrono::duration<double>(moment(rng)));
        ::kill(pid, sig);
        const int status = wait_for(pid);
        interrupted += WIFSIGNALED(status);
        INFO("round " << round << ", signal " << sig);
        if (sig != SIGKILL) CHECK(temporaries(out, pid).empty());  // an interrupted run removes its own
        // The run started when it holds the lock ("PID on HOST", written after removing stale
        // temporaries, and cleared when a run ends), or when it finished before the signal came.
        const bool finished = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (finished || (fs::exists(out / ".tessera/lock") &&
                         test::read_file(out / ".tessera/lock").rfind(std::to_string(pid) + " on ", 0) == 0)) {
            for (const pid_t earlier : killed) CHECK(temporaries(out, earlier).empty());
            started_after_kill += !killed.empty();
            killed.clear();
        }
        if (sig == SIGKILL) killed.push_back(pid);
        for (const auto& f : test::list_files(out)) {
            if (f.find(".tessera-tmp-") != std::string::npos) continue;  // a SIGKILL's, removed by the next run
            INFO(f);
            REQUIRE(std::find(ref_files.begin(), ref_files.end(), f) != ref_files.end());
            CHECK(test::read_file(out / f) == test::read_file(dir.path / "ref" / f));  // whole, never partial
        }
    }
    CHECK(kills >= 20);
    CHECK(interrupted > 0);  // some kills landed mid-run
    CHECK(started_after_kill >= 10);  // and most runs after a kill got going before theirs
    const auto done = test::tessera("run '" + job.string() + "' --out '" + out.string() + "' --json --quiet");
    REQUIRE(done.exit_code == 0);
    CHECK(temporaries(out).empty());
    CHECK(test::list_files(out) == ref_files);
    for (const auto& f : ref_files) CHECK(test::read_file(out / f) == test::read_file(dir.path / "ref" / f));
    // And a run after that one redoes nothing.
    const auto again = test::tessera("run '" + job.string() + "' --out '" + out.string() + "'");
    CHECK(again.out.find("3 sections skipped") != std::string::npos);
}
