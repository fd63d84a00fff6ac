#pragma once

#include <filesystem>
#include <string_view>

#include "ukms/base/expected.hpp"

namespace ukms {

/// Writes `content` to `path` atomically: a temporary file in the same folder,
/// flushed and fsync'ed, then renamed over the target. On any failure the original
/// file is untouched and the temporary removed; the error names the path and cause.
/// A replaced file keeps its permission bits; a symbolic link is followed, so the
/// file it names is replaced and the link stays.
Status write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Test hook: makes the next write_file_atomically fail at a stage ("write",
/// "rename"), to prove a failed save leaves the original intact.
enum class AtomicWriteFault { none, write, rename };
void inject_atomic_write_fault(AtomicWriteFault fault);

/// The whole file, or an error naming the path.
Expected<std::string> read_file(const std::filesystem::path& path);

}  // namespace ukms
