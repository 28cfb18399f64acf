// An output folder as a run uses it: checked before any work (exists as a folder or can be
// created, writable, no output name taken by a folder), then locked for the run so that two
// runs never mix their files, and cleared of the temporaries a killed run left.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace tessera::job {

struct PlannedOutput {
    std::string name;  // in the folder
    SourcePos pos;     // of the section that writes it
};

// Throws tessera::Error (exit 2) for a folder that cannot take these outputs. Writes nothing.
void check_output_folder(const std::filesystem::path& folder, const std::vector<PlannedOutput>& outputs);

// A run of whole jobs holds its folder alone; the tasks of a batch (`tessera run JOB --section
// NAME`, one per Slurm array task, perhaps on several machines) share it, each holding its own
// section alone (SectionLock), so that they run side by side and never write one file at once.
class OutputFolderLock {
public:
    // Creates the folder and takes FOLDER/.tessera/lock, alone (then removes stale temporaries)
    // or shared; held the other way: tessera::Error naming the holder.
    explicit OutputFolderLock(const std::filesystem::path& folder, bool shared = false);
    ~OutputFolderLock();
    OutputFolderLock(const OutputFolderLock&) = delete;
    OutputFolderLock& operator=(const OutputFolderLock&) = delete;
    int removed_temporaries() const { return removed_; }

private:
    int fd_ = -1;
    int removed_ = 0;
    bool named_ = false;  // holds it alone, its name written in it
};

// A section's hold on its files in a shared folder: FOLDER/.tessera/sections/NAME.lock (held by
// another task: tessera::Error naming it); then removes the temporaries a killed task left
// beside those files.
class SectionLock {
public:
    SectionLock(const std::filesystem::path& folder, const std::string& name, const std::vector<std::string>& outputs);
    ~SectionLock();
    SectionLock(const SectionLock&) = delete;
    SectionLock& operator=(const SectionLock&) = delete;
    int removed_temporaries() const { return removed_; }

private:
    int fd_ = -1;
    int removed_ = 0;
};

}  // namespace tessera::job
