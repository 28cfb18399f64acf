#include "core/atomic_file.hpp"

#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "core/error.hpp"

namespace tessera {

namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)) {
    if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
    temp_ = target_;
    temp_ += ".tmp-" + std::to_string(::getpid());
}

AtomicOutput::~AtomicOutput() {
    if (!committed_) {
        std::error_code ec;
        fs::remove(temp_, ec);
    }
}

void AtomicOutput::commit() {
    std::error_code ec;
    fs::rename(temp_, target_, ec);
    if (ec) throw std::runtime_error("cannot rename " + temp_.string() + " to " + target_.string() + ": " + ec.message());
    committed_ = true;
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
    AtomicOutput out(path);
    {
        std::ofstream f(out.temp(), std::ios::binary | std::ios::trunc);
        f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        f.close();
        if (!f) throw std::runtime_error("cannot write " + out.temp().string());
    }
    out.commit();
}

}  // namespace tessera
