#include "core/error.hpp"

namespace tessera {

// One line, always: messages from libraries (librsvg, toml++) may carry newlines.
static std::string one_line(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

static std::string format(const std::string& raw, const SourcePos& pos) {
    const std::string message = one_line(raw);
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
