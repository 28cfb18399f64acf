#include "job/context.hpp"

namespace tessera::job {

Rng Context::rng(const std::string& kind, const std::string& name) const {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a: stable across platforms
    for (const char c : kind + "/" + name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return Rng(seed).derive(h);
}

}  // namespace tessera::job
