// One error type for bad input (exit code 2), carrying a file position when there is one.
#pragma once
#include <stdexcept>
#include <string>

namespace tessera {

struct SourcePos {
    std::string file;  // empty when the error is not tied to a file
    int line = 0;      // 1-based; 0 when unknown
    int column = 0;    // 1-based; 0 when unknown
};

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message, SourcePos pos = {});
    const SourcePos& pos() const { return pos_; }
    const std::string& message() const { return message_; }
    // "FILE:LINE:COL: message", "FILE: message" or "message", as the CLI prints it.
    std::string formatted() const;

private:
    SourcePos pos_;
    std::string message_;
};

}  // namespace tessera
