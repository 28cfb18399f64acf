#include "cli/options.hpp"

namespace tessera::cli {

bool parse_options(const Args& args, const std::string& usage, po::options_description& desc,
                   const po::positional_options_description& pos, po::variables_map& vm) {
    desc.add_options()("help,h", "show this help");
    po::store(po::command_line_parser(args).options(desc).positional(pos).run(), vm);
    if (vm.count("help")) {
        std::cout << "Usage: " << usage << "\n\n" << desc << "\n";
        return false;
    }
    po::notify(vm);
    return true;
}

}  // namespace tessera::cli
