#include "job/output_folder.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/atomic_file.hpp"

namespace fs = std::filesystem;

namespace tessera::job {

void check_output_folder(const fs::path& folder, const std::vector<PlannedOutput>& outputs) {
    std::error_code ec;
    fs::path existing = folder;  // the folder, or its nearest existing ancestor
    while (!fs::exists(existing, ec) && existing.has_relative_path() && existing.has_parent_path()) existing = existing.parent_path();
    if (existing.empty()) existing = ".";
    if (!fs::is_directory(existing, ec))
        throw Error("output folder " + folder.string() + " cannot be created: " + existing.string() + " is not a folder");
    if (::access(existing.c_str(), W_OK | X_OK) != 0)
        throw Error("output folder " + folder.string() + " is not writable" + (existing == folder ? "" : " (" + existing.string() + " is not)") +
                    ": " + std::strerror(errno));
    if (existing != folder) return;
    for (const auto& out : outputs)
        if (fs::symlink_status(folder / out.name, ec).type() == fs::file_type::directory)
            throw Error("output " + (folder / out.name).string() + " is a folder; a file of that name cannot be written", out.pos);
}

namespace {

// "PID on HOST": tasks of a batch may run on several machines sharing the folder.
std::string holder_name() {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    return std::to_string(::getpid()) + " on " + host;
}

std::string read_holder(int fd) {
    char holder[300] = {};
    const ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
    const std::string s = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "";
    return s.empty() ? "unknown" : s.substr(0, s.find('\n'));
}

// Opens FILE and flocks it without waiting (op: LOCK_EX or LOCK_SH); -1 when another holds it.
// flock also locks across machines on NFS (Linux turns it into a whole-file POSIX lock there).
int try_lock(const fs::path& file, int op, int& fd) {
    fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw Error("cannot create the lock " + file.string() + ": " + std::strerror(errno));
    return ::flock(fd, op | LOCK_NB);
}

void write_holder(int fd) {
    const std::string name = holder_name() + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, name.data(), name.size(), 0) != static_cast<ssize_t>(name.size())) {
        // the lock itself holds; only the holder's name is missing for a waiting run
    }
}

// The name is the holder's only while it holds the lock: cleared before the flock is released,
// so the record a finished run leaves is the same in every folder (outputs compare byte for
// byte, .tessera included). A killed run leaves its name; the kernel releases its flock.
void release(int fd, bool named) {
    if (fd < 0) return;
    if (named && ::ftruncate(fd, 0) != 0) {
        // a stale name is only shown to a later run that finds the lock held
    }
    ::close(fd);
}

}  // namespace

OutputFolderLock::OutputFolderLock(const fs::path& folder, bool shared) {
    const fs::path record = folder / ".tessera";
    fs::create_directories(record);
    if (try_lock(record / "lock", shared ? LOCK_SH : LOCK_EX, fd_) != 0) {
        // Held alone by a run (named in the file), or shared by the tasks of a batch.
        const bool by_tasks = !shared && ::flock(fd_, LOCK_SH | LOCK_NB) == 0;
        const std::string holder = read_holder(fd_);
        ::close(fd_);
        throw Error("output folder " + folder.string() + " is in use by " +
                    (by_tasks ? std::string("the tasks of a tessera batch") : "another tessera run (pid " + holder + ")") +
                    "; wait for it to finish or choose another output folder");
    }
    if (shared) return;  // other tasks' temporaries may be live: each section clears its own
    // Temporaries of killed runs go first: the holder's name in the lock says this run has started.
    removed_ = remove_stale_temporaries(folder) + remove_stale_temporaries(record);
    write_holder(fd_);
    named_ = true;
}

OutputFolderLock::~OutputFolderLock() { release(fd_, named_); }

SectionLock::SectionLock(const fs::path& folder, const std::string& name, const std::vector<std::string>& outputs) {
    const fs::path locks = folder / ".tessera" / "sections";
    fs::create_directories(locks);
    if (try_lock(locks / (name + ".lock"), LOCK_EX, fd_) != 0) {
        const std::string holder = read_holder(fd_);
        ::close(fd_);
        throw Error("section " + name + " of output folder " + folder.string() + " is being written by another tessera run (pid " + holder +
                    "); wait for it to finish");
    }
    write_holder(fd_);
    removed_ = remove_stale_temporaries(folder, outputs);
}

SectionLock::~SectionLock() { release(fd_, true); }

}  // namespace tessera::job
