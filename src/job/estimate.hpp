// What a section will need, estimated from its sizes before any work: peak memory, time on
// one core and bytes of files. The figures are rough (within a small factor, from constants
// measured on this project's machines): they exist so that a section that cannot fit is
// refused before it starts, saying how much it would need, not to predict to the second.
#pragma once
#include <cstdint>
#include <string>

#include "core/error.hpp"

namespace tessera::job {

struct Estimate {
    double memory = 0;   // peak bytes, the process's own included
    double seconds = 0;  // on one core
    double output = 0;   // bytes of the files written
};

// The process, its libraries and loaded inputs before a section adds its own (measured
// 2026-12-22 with /usr/bin/time: 34-37 MiB for a 50 mm tile, layout only or drawn; 34 MiB for a
// 256 x 256 grey Magic Sheet set).
constexpr double kBaseMemory = 40.0 * (1 << 20);

// "512 B", "3.4 MiB", "1.2 GiB".
std::string human_bytes(double bytes);
// "4G", "512M", "1.5GiB", "200MB", "100000000": bytes (K/M/G/T are powers of 1024).
// Throws tessera::Error naming what (an option) for anything else, or for less than 1 MiB.
double parse_bytes(const std::string& text, const std::string& what);
// Half of the machine's memory, or of the cgroup's limit when that is lower: a default that
// leaves room for the rest of the machine.
double default_memory_budget();

// Throws tessera::Error at pos when e.memory is over budget: "<what> would need about X of
// memory, more than the Y --max-memory allows: ...".
void check_memory(const Estimate& e, double budget, const std::string& what, const SourcePos& pos);

}  // namespace tessera::job
