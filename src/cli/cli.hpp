// The `tessera` program: subcommand dispatch, and the exit-code contract
// (0 done; 2 bad input, one positioned message on stderr; 1 internal failure).
#pragma once
#include <string>
#include <vector>

namespace tessera::cli {

using Args = std::vector<std::string>;  // the arguments after the subcommand name

struct Command {
    const char* name;
    const char* summary;
    int (*run)(const Args& args);
};

// Every subcommand, in the order `tessera --help` lists them (commands.cpp).
const std::vector<Command>& commands();

int main(int argc, char** argv);

}  // namespace tessera::cli
