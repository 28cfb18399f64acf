#include "core/atomic_file.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <mutex>
#include <set>
#include <unistd.h>

#include "core/error.hpp"

namespace tessera {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTempMark = ".tessera-tmp-";

// The temporaries this process has open, in a fixed table a signal handler can walk without
// allocating: state 0 free, 1 being filled, 2 holds a path.
struct Slot {
    std::atomic<int> state{0};
    char path[4096];
};
Slot slots[256];

int claim_slot(const fs::path& p) {
    const std::string& s = p.native();
    if (s.size() >= sizeof(Slot::path)) return -1;  // then only the next run removes it
    for (int i = 0; i < static_cast<int>(std::size(slots)); ++i) {
        int expected = 0;
        if (slots[i].state.compare_exchange_strong(expected, 1)) {
            std::memcpy(slots[i].path, s.c_str(), s.size() + 1);
            slots[i].state = 2;
            return i;
        }
    }
    return -1;
}

void release_slot(int i) {
    if (i >= 0) slots[i].state = 0;
}

extern "C" void remove_and_reraise(int sig) {
    for (Slot& s : slots)
        if (s.state == 2) ::unlink(s.path);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

std::mutex sets_mutex;
std::map<fs::path, OutputSet*> sets;  // target -> the set that commits it

fs::path key(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

void sync_path(const fs::path& p, int flags) {
    const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error("cannot open " + p.string() + ": " + std::strerror(errno));
    const int r = ::fsync(fd);
    const int e = errno;
    ::close(fd);
    if (r != 0 && e != EINVAL) throw std::runtime_error("cannot sync " + p.string() + ": " + std::strerror(e));
}

void sync_folder(const fs::path& file) {
    sync_path(file.has_parent_path() ? file.parent_path() : fs::path("."), O_RDONLY | O_DIRECTORY);
}

void rename_onto(const fs::path& temp, const fs::path& target) {
    if (::rename(temp.c_str(), target.c_str()) != 0)
        throw std::runtime_error("cannot rename " + temp.string() + " to " + target.string() + ": " + std::strerror(errno));
}

// A folder at the target, or a file where one of its folders goes, is a bad output path given
// by the user (exit 2), found before anything is written, not an internal failure.
void check_output_path(const fs::path& target) {
    std::error_code ec;
    if (fs::is_directory(target, ec)) throw Error("is a folder, not a file", {target.string()});
    for (fs::path p = target.parent_path(); !p.empty(); p = p.parent_path()) {
        if (fs::exists(p, ec)) {
            if (!fs::is_directory(p, ec)) throw Error("is a file, not a folder", {p.string()});
            break;
        }
        if (p == p.parent_path()) break;
    }
}

}  // namespace

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)) {
    check_output_path(target_);
    if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
    static std::atomic<unsigned> counter{0};
    temp_ = target_;
    temp_ += kTempMark + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    ::unlink(temp_.c_str());  // a planted symlink is removed, not written through
    slot_ = claim_slot(temp_);
}

AtomicOutput::~AtomicOutput() {
    if (!committed_) {
        ::unlink(temp_.c_str());
        release_slot(slot_);
    }
}

void AtomicOutput::commit() {
    sync_path(temp_, O_RDONLY);
    {
        std::lock_guard<std::mutex> lock(sets_mutex);
        const auto it = sets.find(key(target_));
        if (it != sets.end()) {
            it->second->staged_.push_back({temp_, target_, slot_});
            committed_ = true;
            return;
        }
    }
    rename_onto(temp_, target_);
    committed_ = true;
    release_slot(slot_);
    sync_folder(target_);
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
    AtomicOutput out(path);
    const int fd = ::open(out.temp().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot create " + out.temp().string() + ": " + std::strerror(errno));
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int e = errno;
            ::close(fd);
            throw std::runtime_error("cannot write " + out.temp().string() + ": " + std::strerror(e));
        }
        done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) throw std::runtime_error("cannot write " + out.temp().string() + ": " + std::strerror(errno));
    out.commit();
}

OutputSet::OutputSet(const std::vector<fs::path>& targets) {
    std::lock_guard<std::mutex> lock(sets_mutex);
    for (const fs::path& t : targets)
        if (sets.emplace(key(t), this).second) targets_.push_back(key(t));
}

OutputSet::~OutputSet() {
    std::lock_guard<std::mutex> lock(sets_mutex);
    for (const fs::path& t : targets_) sets.erase(t);
    for (const Staged& s : staged_) {
        ::unlink(s.temp.c_str());
        release_slot(s.slot);
    }
}

void OutputSet::commit() {
    std::vector<Staged> staged;
    {
        std::lock_guard<std::mutex> lock(sets_mutex);
        staged.swap(staged_);
    }
    std::size_t done = 0;
    try {
        for (; done < staged.size(); ++done) {
            rename_onto(staged[done].temp, staged[done].target);
            release_slot(staged[done].slot);
        }
        std::set<fs::path> folders;
        for (const Staged& s : staged) folders.insert(key(s.target).parent_path());
        for (const fs::path& f : folders) sync_path(f, O_RDONLY | O_DIRECTORY);
    } catch (...) {
        for (std::size_t i = done; i < staged.size(); ++i) {
            ::unlink(staged[i].temp.c_str());
            release_slot(staged[i].slot);
        }
        throw;
    }
}

int remove_stale_temporaries(const fs::path& folder, const std::vector<std::string>& of) {
    int removed = 0;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        const std::size_t mark = name.find(kTempMark);
        if (mark == std::string::npos || entry.symlink_status().type() != fs::file_type::regular) continue;
        if (!of.empty() && std::find(of.begin(), of.end(), name.substr(0, mark)) == of.end()) continue;
        if (::unlink(entry.path().c_str()) == 0) ++removed;
    }
    return removed;
}

void remove_temporaries_on_signal() {
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_and_reraise);
}

}  // namespace tessera
