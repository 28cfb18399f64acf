// `tessera run JOB.toml [--out DIR] [--jobs N] [--quiet]`
#include <iostream>

#include "cli/options.hpp"
#include "job/job.hpp"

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
    job::RunOptions options;
    if (vm.count("out")) options.out_dir = out_dir;
    options.threads = jobs;
    options.quiet = vm.count("quiet") > 0;
    job::run_job(job::parse_job(job_file, options));
    return 0;
}

}  // namespace tessera::cli
