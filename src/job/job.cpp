#include "job/job.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <tuple>
#include <thread>
#include <unistd.h>

#include "job/manifest.hpp"
#include "job/runner.hpp"

namespace fs = std::filesystem;

namespace tessera::job {

namespace {

// A name becomes part of output file names: keep it a plain stem, no paths or surprises.
bool plain_stem(const std::string& s) {
    if (s.empty() || s.size() > 100 || s[0] == '.' || s[0] == '-') return false;
    for (const char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
    return true;
}

std::string section_name(TableReader& t, std::set<std::string>& names) {
    const auto name = t.string("name");
    t.require(name.has_value(), "name", "is required");
    t.require(plain_stem(*name), "name",
              "'" + *name + "' is not a plain file-name stem (letters, digits, '-', '_', '.'; no leading '.' or '-')");
    t.require(names.insert(*name).second, "name", "'" + *name + "' is used by another section");
    return *name;
}

bool inside(const fs::path& p, const fs::path& folder) {
    const fs::path rel = p.lexically_relative(fs::weakly_canonical(folder));
    return !rel.empty() && *rel.begin() != "..";
}

// An output must never replace a file the job reads (or the job file itself), nor another
// section's output (names such as "a-common" and "a" can collide).
void check_no_input_overwritten(const fs::path& output_dir, const std::vector<std::pair<std::string, SourcePos>>& outputs,
                                std::vector<fs::path> inputs, const fs::path& job_file) {
    inputs.push_back(job_file);
    std::set<fs::path> read;
    for (const auto& p : inputs) read.insert(fs::weakly_canonical(p));
    std::set<fs::path> written;
    for (const auto& [name, pos] : outputs) {
        // The folder resolved, not the file: a symlink at an output is replaced, never followed.
        const fs::path out = fs::weakly_canonical(output_dir) / name;
        if (read.count(out)) throw Error("output " + out.string() + " would overwrite an input of this job", pos);
        if (!written.insert(out).second) throw Error("output " + out.string() + " is written by another section too", pos);
    }
}

}  // namespace

Job parse_job(const fs::path& file, const RunOptions& options) { return parse_job(file, read_toml(file, "job file"), options); }

Job parse_job(const fs::path& file, std::string_view text, const RunOptions& options) {
    return parse_job(file, parse_toml(text, file, "job file"), options);
}

Job parse_job(const fs::path& file, const toml::table& root, const RunOptions& options) {
    Job job;
    job.file = file;
    TableReader top(root, file, "job");
    if (options.confine) top.confine_inputs(fs::absolute(file).parent_path());
    const auto version = top.integer("version");
    top.require(version.has_value(), "version", "is required (version = 1)");
    top.require(*version == 1, "version", "= " + std::to_string(*version) + " is not supported (this Tessera reads version 1)");
    const auto output_dir = top.string("output_dir").value_or("out");
    top.require(!output_dir.empty(), "output_dir", "is empty");
    // A job (perhaps from outside) writes only below its own folder or the folder tessera runs
    // in (examples write to ../out from the project root); --out is the operator's choice.
    const fs::path resolved = fs::weakly_canonical(fs::absolute(file).parent_path() / output_dir);
    top.require(options.out_dir || (!fs::path(output_dir).is_absolute() &&
                                    (inside(resolved, fs::absolute(file).parent_path()) || inside(resolved, fs::current_path()))),
                "output_dir", "'" + output_dir + "' is outside the job file's folder and the current folder (use --out to write elsewhere)");
    const auto seed = top.integer("seed").value_or(1);
    top.require(seed >= 0, "seed", "must be a non-negative integer");
    std::string supported;  // "a [[tile]] or a [[magic_sheet]]"
    for (const SectionKind& kind : section_kinds())
        if (!kind.parse)
            top.require(!top.has(kind.key), kind.key, "sections ([[" + kind.key + "]]) are not supported yet");
        else
            supported += (supported.empty() ? "a [[" : " or a [[") + kind.key + "]]";

    // Every section of every kind, in the order of the file.
    struct Table {
        const SectionKind* kind;
        TableReader reader;
    };
    std::vector<Table> tables;
    for (const SectionKind& kind : section_kinds())
        if (kind.parse)
            for (auto& t : top.tables(kind.key)) tables.push_back({&kind, std::move(t)});
    std::stable_sort(tables.begin(), tables.end(), [](const Table& a, const Table& b) {
        const SourcePos pa = a.reader.pos(), pb = b.reader.pos();
        return std::tie(pa.line, pa.column) < std::tie(pb.line, pb.column);
    });

    std::set<std::string> names;
    std::vector<std::pair<std::string, SourcePos>> outputs;  // every file the job will write
    const double budget = options.max_memory > 0 ? options.max_memory : default_memory_budget();
    for (auto& [kind, t] : tables) {
        const std::string name = section_name(t, names);
        const std::size_t inputs_before = top.inputs().size();
        job.sections.push_back(kind->parse(t, name));
        check_memory(job.sections.back().need, budget, kind->key + " '" + name + "'", t.pos("name"));
        const std::string key = kind->key + "/" + name;
        std::ostringstream text;
        text << toml::toml_formatter(t.table());
        Digest digest;
        digest.add(TESSERA_VERSION).add(std::to_string(seed)).add(key).add(text.str());
        for (std::size_t i = inputs_before; i < top.inputs().size(); ++i) digest.add_file(top.inputs()[i]);
        job.ids.push_back({key, digest.hex()});
        for (const auto& f : job.sections.back().outputs) outputs.emplace_back(f, t.pos("name"));
    }
    top.finish();
    if (job.sections.empty()) throw Error("job has no sections: add " + supported, top.pos());

    job.context.output_dir = options.out_dir ? *options.out_dir : file.parent_path() / output_dir;
    check_no_input_overwritten(job.context.output_dir, outputs, top.inputs(), file);
    job.context.seed = static_cast<std::uint64_t>(seed);
    job.context.threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    job.context.progress = !options.quiet && ::isatty(STDERR_FILENO);
    return job;
}

void run_job(const Job& job) { run_jobs({job}, {}); }

}  // namespace tessera::job
