// The small pieces of JSON output the CLI and reports need (they print JSON, never parse it).
#pragma once
#include <string>

namespace tessera {

// A JSON number with `significant` digits; non-finite values become null.
std::string json_number(double v, int significant = 9);
// A JSON string literal: quotes, backslashes and control characters escaped.
std::string json_string(const std::string& s);

}  // namespace tessera
