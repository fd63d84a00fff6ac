// The lint rejects each deliberately broken file in tests/lint/broken/<format>/<rule>/
// with that rule (the files are the case-study-1 golden files with one fault each).
#include <doctest/doctest.h>

#include <filesystem>

#include "test_chains.hpp"
#include "ukms/io/atomic_file.hpp"
#include "ukms_lint/lint.hpp"

namespace ukms::test {

TEST_CASE("lint: every broken file is rejected for its rule, one rule per folder") {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(UKMS_SOURCE_DIR) / "tests/lint/broken";
  const Chain chain = irb6400();
  int cases = 0;
  for (const auto& format : fs::directory_iterator(root))
    for (const auto& rule : fs::directory_iterator(format.path())) {
      std::vector<ExportedFile> files;
      for (const auto& f : fs::directory_iterator(rule.path())) {
        auto text = read_file(f.path());
        REQUIRE(text.has_value());
        files.push_back({f.path().filename().string(), *text});
      }
      lint::LintOptions o;
      o.chain = &chain;
      const lint::LintResult r = lint::lint_files(format.path().filename().string(), files, o);
      CAPTURE(rule.path().string());
      CHECK_MESSAGE(r.has(rule.path().filename().string()), "findings:\n" << r.report());
      ++cases;
    }
  CHECK(cases >= 30);
}

}  // namespace ukms::test
