// Bad job files: each gives one positioned line on stderr, exit code 2, and no output.
#include <catch2/catch.hpp>

#include <regex>

#include "support.hpp"

namespace {

std::string leaf() { return (test::shared_dir() / "elements/twemoji/leaf.svg").string(); }

std::string good_tile(const std::string& extra_tile = "", const std::string& extra_class = "") {
    return "version = 1\noutput_dir = \"out\"\nseed = 3\n\n[[tile]]\nname = \"t\"\nsize_mm = [40, 30]\n"
           "dpi = 72\nformats = [\"png\"]\n" + extra_tile +
           "\n[[tile.class]]\nelement = \"" + leaf() + "\"\nsize_mm = 6\n" + extra_class;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    return s.replace(s.find(from), from.size(), to);
}

struct Case {
    const char* what;
    std::string job;
    int line;         // expected line of the position (0: any)
    const char* word; // a word the message must contain
};

}  // namespace

TEST_CASE("bad job files give one positioned line, exit 2 and no output", "[job][errors]") {
    test::TempDir dir;
    test::write_file(dir.path / "bad.svg", "<svg xmlns='http://www.w3.org/2000/svg'><rect width=");
    // Well-formed SVGs that paint no visible pixel: nothing to fit an "auto" proxy on.
    test::write_file(dir.path / "none.svg", "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
                                            "<rect width='10' height='10' fill='none'/></svg>");
    test::write_file(dir.path / "clear.svg", "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
                                             "<circle cx='5' cy='5' r='4' opacity='0'/></svg>");
    test::write_file(dir.path / "fake.png", "GIF89a, named .png");
    std::filesystem::copy_file(leaf(), dir.path / "own.svg");
    std::filesystem::copy_file(test::shared_dir() / "images/moon.png", dir.path / "map.png");
    const std::string camera = (test::shared_dir() / "images/camera.png").string();
    const std::string moon = (test::shared_dir() / "images/moon.png").string();
    const std::vector<Case> cases = {
        {"syntax error", "version = 1\n[[tile]\nname = \"t\"\n", 2, ""},
        {"unknown key", good_tile("colour = \"#FFFFFF\"\n"), 10, "unknown key 'colour'"},
        {"wrong type", good_tile("export_samples = \"yes\"\n"), 10, "'export_samples' must be true or false"},
        {"wrong type in a class", good_tile("", "ratio = \"big\"\n"), 14, "'ratio' must be a number"},
        {"negative size", "version = 1\n[[tile]]\nname = \"t\"\nsize_mm = [-40, 30]\n[[tile.class]]\nelement = \"" + leaf() + "\"\nsize_mm = 6\n", 4, "positive"},
        {"negative ratio", good_tile("", "ratio = -1\n"), 14, "ratio"},
        {"unknown enum value", good_tile("repeat = \"diagonal\"\n"), 10, "expected one of"},
        {"drop fraction of 1", good_tile("repeat = \"drop\"\ndrop_fraction = 1\n"), 11, "strictly between 0 and 1"},
        {"drop fraction not a fraction", good_tile("repeat = \"drop\"\ndrop_fraction = \"one third\"\n"), 11, "fraction such as"},
        {"drop fraction of 0", good_tile("repeat = \"drop\"\ndrop_fraction = 0\n"), 11, "strictly between 0 and 1"},
        {"negative drop fraction", good_tile("repeat = \"brick\"\ndrop_fraction = -0.25\n"), 11, "strictly between 0 and 1"},
        {"drop fraction of 3/2", good_tile("repeat = \"brick\"\ndrop_fraction = \"3/2\"\n"), 11, "strictly between 0 and 1"},
        {"drop fraction on a straight repeat", good_tile("drop_fraction = 0.3\n"), 10, "only applies"},
        {"no formats and no samples", replaced(good_tile(), "formats = [\"png\"]", "formats = []"), 9, "layout-only"},
        {"fill of 0", good_tile("fill = 0\n"), 10, "fill"},
        {"unknown spread", good_tile("spread = \"lloyd\"\n"), 10, "expected one of 'poisson', 'relaxed'"},
        {"relaxed flow class", good_tile("spread = \"relaxed\"\n[tile.flow]\nstrokes = [[[1, 2], [3, 4]]]\n", "orientation = \"flow\"\n"), 10, "'relaxed' does not apply"},
        {"proxy_scale of 0", good_tile("", "proxy_scale = 0\n"), 14, "proxy_scale"},
        {"flow stroke with one point", good_tile("[tile.flow]\nstrokes = [[[1, 2], [3, 4]], [[5, 6]]]\n", "orientation = \"flow\"\n"), 11, "two distinct points"},
        {"flow stroke of one repeated point", good_tile("[tile.flow]\nstrokes = [[[5, 6], [5, 6]]]\n", "orientation = \"flow\"\n"), 11, "two distinct points"},
        {"flow class without strokes", good_tile("", "orientation = \"flow\"\n"), 14, "[tile.flow]"},
        {"range over 360 degrees", good_tile("", "orientation = \"range\"\nrange_deg = 400\n"), 15, "between 0 and 360"},
        {"density map not a PNG", good_tile("[tile.density]\nmap = \"bad.svg\"\n"), 11, "PNG"},
        {"density class beyond the classes", good_tile("[tile.density]\nmap = \"map.png\"\nclass = 1\n"), 12, "names no [[tile.class]]"},
        {"density map named .png, not a PNG", good_tile("[tile.density]\nmap = \"fake.png\"\n"), 11, "not a PNG"},
        {"auto proxy of an SVG that paints nothing", replaced(good_tile("", "proxy = \"auto\"\n"), leaf(), "none.svg"), 12, "paints nothing"},
        {"auto proxy of a fully transparent SVG", replaced(good_tile("", "proxy = \"auto\"\n"), leaf(), "clear.svg"), 12, "paints nothing"},
        {"clip on a periodic repeat", good_tile("repeat = \"mirror\"\nclip = \"inside\"\n"), 11, "bounded"},
        {"unknown format", replaced(good_tile(), "[\"png\"]", "[\"png\", \"gif\"]"), 9, "'gif', expected one of 'pdf'"},
        {"format twice", replaced(good_tile(), "[\"png\"]", "[\"png\", \"png\"]"), 9, "lists 'png' twice"},
        {"malformed colour", good_tile("background = \"#12345\"\n"), 10, "#RRGGBB"},
        {"missing element file", replaced(good_tile(), leaf(), "nope.svg"), 12, "no such file"},
        {"unreadable SVG", replaced(good_tile(), leaf(), "bad.svg"), 12, "SVG"},
        {"tile with no classes", "version = 1\n[[tile]]\nname = \"t\"\nsize_mm = [40, 30]\n", 0, "[[tile.class]]"},
        {"unsupported version", "version = 2\n[[tile]]\nname = \"t\"\n", 1, "version"},
        {"name not a plain stem", replaced(good_tile(), "name = \"t\"", "name = \"../t\""), 6, "plain file-name stem"},
        {"absurd size", replaced(replaced(good_tile(), "size_mm = [40, 30]", "size_mm = [1000000, 1000000]"), "dpi = 72", "dpi = 1200"), 7, "too large"},
        {"duplicate key", good_tile("dpi = 300\n"), 10, ""},
        {"duplicate section name", good_tile() + "\n[[tile]]\nname = \"t\"\n", 16, "used by another"},
        {"later section", good_tile() + "\n[[coloring]]\nname = \"m\"\n", 0, "coloring"},
        {"unknown profile", good_tile("profile = \"billboard\"\n"), 10, "billboard"},
        {"tile wider than its profile", replaced(good_tile("profile = \"wallpaper-300dpi\"\n"), "size_mm = [40, 30]", "size_mm = [600, 30]"), 7, "508 mm"},
        {"output overwrites an input", replaced(replaced(replaced(good_tile(), leaf(), "own.svg"), "output_dir = \"out\"", "output_dir = \".\""),
                                               "name = \"t\"\nsize_mm = [40, 30]\ndpi = 72\nformats = [\"png\"]", "name = \"own\"\nsize_mm = [40, 30]\ndpi = 72\nformats = [\"svg\"]"), 6, "overwrite an input"},
        {"two sections write one file", replaced(replaced(good_tile(), "formats = [\"png\"]", "formats = [\"pdf\"]"), "name = \"t\"", "name = \"x-common\"") +
                                            "\n[[magic_sheet]]\nname = \"x\"\ncommon = \"" + camera + "\"\nshares = [\"" + moon +
                                            "\"]\nsecrets = [\"" + camera + "\"]\n", 16, "another section"},
        {"version missing", "[[tile]]\nname = \"t\"\n", 0, "version"},
    };
    for (const auto& c : cases) {
        INFO(c.what << "\n" << c.job);
        const auto job = dir.path / "job.toml";
        test::write_file(job, c.job);
        const auto before = test::list_files(dir.path);
        const auto r = test::tessera("run '" + job.string() + "' --quiet");
        INFO("stderr: " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        const std::regex positioned("^" + job.string() + ":(\\d+)(:\\d+)?: .+\n$");
        std::smatch m;
        const bool has_pos = std::regex_match(r.err, m, positioned);
        CHECK(has_pos);
        if (has_pos && c.line) CHECK(std::stoi(m[1]) == c.line);
        CHECK(r.err.find(c.word) != std::string::npos);
        CHECK(test::list_files(dir.path) == before);  // nothing written, not even the output dir
    }
}

TEST_CASE("a missing job file and bad usage exit 2", "[job][errors]") {
    CHECK(test::tessera("run /nonexistent/job.toml").exit_code == 2);
    CHECK(test::tessera("run").exit_code == 2);
    CHECK(test::tessera("run a.toml --bogus").exit_code == 2);
    CHECK(test::tessera("frobnicate").exit_code == 2);
    const auto v = test::tessera("--version");
    CHECK(v.exit_code == 0);
    CHECK(v.out.rfind("tessera ", 0) == 0);
    CHECK(test::tessera("run --help").exit_code == 0);
}
