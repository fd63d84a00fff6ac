#pragma once
// Reading ExportOptions::settings (per-robot options such as "fanuc.j23_coupling")
// and the export timestamp. Errors name the setting and the accepted values.

#include <initializer_list>
#include <string>
#include <string_view>

#include "ukms/base/expected.hpp"
#include "ukms/export/exporter.hpp"

namespace ukms {

/// Fails when a setting starting with `prefix` (e.g. "fanuc.") is not in `known`:
/// a misspelt per-robot option must not be ignored silently.
Status check_known_settings(const ExportOptions& options, std::string_view prefix,
                            std::initializer_list<std::string_view> known);

/// An integer setting in [min, max], or `fallback` when absent.
Expected<int> setting_int(const ExportOptions& options, std::string_view key, int fallback, int min,
                          int max);

/// One of `choices`, or `fallback` when absent.
Expected<std::string> setting_choice(const ExportOptions& options, std::string_view key,
                                     std::string_view fallback,
                                     std::initializer_list<std::string_view> choices);

/// A calendar time, UTC.
struct Timestamp {
  int year = 1970, month = 1, day = 1, hour = 0, minute = 0, second = 0;
};

/// ExportOptions::timestamp parsed ("YYYY-MM-DD hh:mm:ss"), or the current UTC time
/// when it is empty. The error quotes the text.
Expected<Timestamp> export_timestamp(const ExportOptions& options);

}  // namespace ukms
