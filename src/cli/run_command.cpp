// `tessera run JOB.toml [--out DIR] [--jobs N] [--quiet]`
#include <iostream>

#include "cli/options.hpp"
#include "core/error.hpp"

namespace tessera::cli {

int run_command(const Args& args) {
    po::options_description desc("Options");
    std::string job_file, out_dir;
    unsigned jobs = 0;
    desc.add_options()("job", po::value(&job_file)->required(), "job file (TOML)")(
        "out", po::value(&out_dir), "output directory (overrides the job's output_dir)")(
        "jobs", po::value(&jobs), "worker threads (default: all cores)")("quiet,q", "no progress on stderr");
    po::positional_options_description pos;
    pos.add("job", 1);
    po::variables_map vm;
    if (!parse_options(args, "tessera run JOB.toml [--out DIR] [--jobs N] [--quiet]", desc, pos, vm)) return 0;
    throw Error("job files are not supported yet", {job_file});
}

}  // namespace tessera::cli
