#include "ukms/io/work_cell.hpp"

namespace ukms {

const Path* WorkCell::find_path(std::string_view name) const {
  for (const Path& p : paths)
    if (p.name == name) return &p;
  return nullptr;
}

Path* WorkCell::find_path(std::string_view name) {
  for (Path& p : paths)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace ukms
