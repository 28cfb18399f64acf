#include "cli/cli.hpp"

#include <boost/program_options/errors.hpp>
#include <cstring>
#include <iostream>

#include "core/error.hpp"

namespace tessera::cli {

static void print_usage(std::ostream& os) {
    os << "Usage: tessera COMMAND [ARGS...]\n\nCommands:\n";
    for (const auto& c : commands()) os << "  " << c.name << std::string(12 - std::strlen(c.name), ' ') << c.summary << "\n";
    os << "\n`tessera COMMAND --help` describes a command. Options: --help, --version.\n";
}

int main(int argc, char** argv) {
    try {
        if (argc < 2) {
            print_usage(std::cerr);
            return 2;
        }
        const std::string name = argv[1];
        if (name == "--help" || name == "-h") {
            print_usage(std::cout);
            return 0;
        }
        if (name == "--version") {
            std::cout << "tessera " << TESSERA_VERSION << "\n";
            return 0;
        }
        for (const auto& c : commands())
            if (name == c.name) return c.run(Args(argv + 2, argv + argc));
        std::cerr << "tessera: unknown command '" << name << "' (see tessera --help)\n";
        return 2;
    } catch (const Error& e) {
        std::cerr << e.formatted() << "\n";
        return 2;
    } catch (const boost::program_options::error& e) {
        std::cerr << "tessera: " << e.what() << " (see --help)\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "tessera: internal error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace tessera::cli
