#pragma once
// The target names of a path's moves, in order: what the path tests compare after
// an edit, a deletion or a save.

#include <string>
#include <vector>

#include "ukms/motion/path.hpp"

namespace ukms::test {

inline std::vector<std::string> targets_of(const Path& path) {
  std::vector<std::string> names;
  for (const PathMove& m : path.moves) names.push_back(m.target);
  return names;
}

}  // namespace ukms::test
