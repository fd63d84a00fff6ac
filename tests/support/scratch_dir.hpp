#pragma once
// A scratch folder of one test process. ctest runs each test case as its own process,
// two at a time, so fixed file names shared by the cases of a suite would race.

#include <unistd.h>

#include <filesystem>
#include <string>

namespace ukms::test {

inline std::filesystem::path scratch_dir(const std::string& area) {
  const std::filesystem::path dir =
      std::filesystem::path(UKMS_BINARY_DIR) / "test-output" / area / std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ukms::test
