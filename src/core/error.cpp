#include "core/error.hpp"

namespace tessera {

static std::string format(const std::string& message, const SourcePos& pos) {
    if (pos.file.empty()) return message;
    std::string out = pos.file;
    if (pos.line > 0) {
        out += ":" + std::to_string(pos.line);
        if (pos.column > 0) out += ":" + std::to_string(pos.column);
    }
    return out + ": " + message;
}

Error::Error(const std::string& message, SourcePos pos)
    : std::runtime_error(format(message, pos)), pos_(std::move(pos)), message_(message) {}

std::string Error::formatted() const { return what(); }

}  // namespace tessera
