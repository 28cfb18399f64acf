#include "cli/options.hpp"

#include <cstdint>
#include <typeinfo>

#include "core/error.hpp"

namespace tessera::cli {

bool parse_options(const Args& args, const std::string& usage, po::options_description& desc,
                   const po::positional_options_description& pos, po::variables_map& vm) {
    desc.add_options()("help,h", "show this help");
    const po::parsed_options parsed = po::command_line_parser(args).options(desc).positional(pos).run();
    po::store(parsed, vm);
    // Boost converts "-1" to an unsigned option as 2^64 - 1 (lexical_cast wraps it around).
    for (const po::option& o : parsed.options) {
        if (!vm.count(o.string_key)) continue;
        const std::type_info& type = vm[o.string_key].value().type();
        if (type != typeid(std::uint64_t) && type != typeid(unsigned)) continue;
        for (const std::string& v : o.value)
            if (v.find('-') != std::string::npos)
                throw Error("--" + o.string_key + " " + v + " is invalid: expected a whole number from 0");
    }
    if (vm.count("help")) {
        std::cout << "Usage: " << usage << "\n\n" << desc << "\n";
        return false;
    }
    po::notify(vm);
    return true;
}

}  // namespace tessera::cli
