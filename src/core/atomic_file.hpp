// Atomic output: write to a temporary file beside the target, then rename, so a failed
// run never leaves a half-written file and never clobbers a previous good one.
#pragma once
#include <filesystem>
#include <string_view>

namespace tessera {

// Writes bytes to path atomically (creating parent directories).
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// For libraries that insist on writing to a path themselves (Cairo, libharu):
// they write temp(); commit() renames it onto the target; the destructor removes an
// uncommitted temporary.
class AtomicOutput {
public:
    explicit AtomicOutput(std::filesystem::path target);
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    const std::filesystem::path& temp() const { return temp_; }
    const std::filesystem::path& target() const { return target_; }
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path temp_;
    bool committed_ = false;
};

}  // namespace tessera
