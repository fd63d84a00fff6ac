#pragma once
// Private to core/io: how numbers and strings are written in work-cell YAML, and a
// flow-style writer for YAML the loader keeps without understanding it.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <string_view>

namespace ukms::io_detail {

/// 12 significant digits: exact for every value a user types, and stable when a
/// value goes through degrees -> radians -> degrees (save, load, save is identical).
std::string format_number(double value);
/// The shortest text that reads back as the same float (colour components).
std::string format_float(float value);

/// A plain scalar when it reads back as the same string, else double-quoted.
void append_text(std::string& out, std::string_view text);

/// The node as one line of flow-style YAML, tags and quoting kept, so that what
/// reads back is the same data.
void append_flow(std::string& out, const YAML::Node& node);
std::string to_flow(const YAML::Node& node);

/// Strict parses of a scalar: the whole text, finite; nullopt otherwise.
std::optional<double> parse_number(std::string_view text);
std::optional<long long> parse_integer(std::string_view text);
std::optional<bool> parse_bool(std::string_view text);
/// A number that parse_number refuses only because a double cannot hold it
/// (1e400, 1e-400): worth "out of range" rather than "not a number".
bool beyond_double(std::string_view text);

}  // namespace ukms::io_detail
