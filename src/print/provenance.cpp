#include "print/provenance.hpp"

#include "core/json.hpp"

namespace tessera::print {

std::string Provenance::text() const {
    return std::string(kSoftware) + "; job " + job_file + "; section " + section + "; seed " + std::to_string(seed) +
           "; hash " + hash;
}

std::vector<std::pair<std::string, std::string>> Provenance::fields() const {
    return {{"Software", kSoftware},
            {"tessera:job", job_file},
            {"tessera:section", section},
            {"tessera:seed", std::to_string(seed)},
            {"tessera:version", TESSERA_VERSION},
            {"tessera:hash", hash}};
}

JsonWriter& provenance_json(JsonWriter& w, const Provenance& p) {
    return w.begin_object()
        .key("software").string(kSoftware)
        .key("job").string(p.job_file)
        .key("section").string(p.section)
        .key("seed").integer(static_cast<long long>(p.seed))
        .key("hash").string(p.hash)
        .end_object();
}

}  // namespace tessera::print
