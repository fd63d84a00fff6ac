#pragma once
// How every command prints its --json result.

#include <nlohmann/json.hpp>
#include <ostream>

namespace ukms::cli {

/// Writes `document` indented, and a newline. File and object names are bytes as the
/// user or a legacy file gave them: bytes that are not UTF-8 come out as U+FFFD
/// rather than failing the command after its files are written.
inline void print_json(std::ostream& out, const nlohmann::json& document) {
  out << document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

}  // namespace ukms::cli
