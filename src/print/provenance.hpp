// How an output file was made, recorded in it so a print shop can remake it exactly: the job
// file's name, the section, the seed, the Tessera version and a hash of the section's table
// and the bytes of its input files. No dates: reruns stay byte-identical.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tessera {
class JsonWriter;
}

namespace tessera::print {

// What every record names as the software: "Tessera 0.1.0".
inline constexpr char kSoftware[] = "Tessera " TESSERA_VERSION;

struct Provenance {
    std::string job_file;  // the job file's name (no folders: they differ between machines)
    std::string section;   // kind/name, e.g. "tile/garden"
    std::uint64_t seed = 0;
    std::string hash;      // the section's digest (job/manifest.hpp: version, seed, table, input bytes)

    bool empty() const { return section.empty(); }
    // One line: "Tessera 0.1.0; job garden.toml; section tile/garden; seed 3; hash 1f...".
    std::string text() const;
    // Key/value pairs (PNG tEXt keywords): Software, tessera:job, tessera:section, tessera:seed,
    // tessera:version, tessera:hash.
    std::vector<std::pair<std::string, std::string>> fields() const;
};

// The record as a report's "provenance" object, the same values as the PDFs and PNGs carry:
//   {"software": "Tessera 0.1.0", "job": "garden.toml", "section": "tile/garden", "seed": 3, "hash": "1f..."}
// Writes a value: call it after w.key("provenance"), the report's last top-level key.
JsonWriter& provenance_json(JsonWriter& w, const Provenance& p);

}  // namespace tessera::print
