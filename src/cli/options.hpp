// Shared option parsing for subcommands: Boost.Program_options with --help on every command.
#pragma once
#include <boost/program_options.hpp>
#include <iostream>

#include "cli/cli.hpp"

namespace tessera::cli {

namespace po = boost::program_options;

// Parses args against desc (positional names in pos). Prints help and returns false
// when --help was given; throws po::error on bad usage (exit 2).
bool parse_options(const Args& args, const std::string& usage, po::options_description& desc,
                   const po::positional_options_description& pos, po::variables_map& vm);

}  // namespace tessera::cli
