#pragma once
// Private to core/io: declared properties (ukms/scene/property.hpp) to and from
// YAML, generically, so an object type from any plugin is saved and loaded with no
// code here. Values are in file units (mm, deg).

#include <yaml-cpp/yaml.h>

#include <string>

#include "ukms/scene/property.hpp"

namespace ukms::io_detail {

/// A problem found in a value: what is wrong, and where (the innermost node).
struct ValueProblem {
  std::string message;
  YAML::Mark mark;
};

/// Reads `node` as a value of `info`'s type (the range is checked later, by
/// Object3D::set). On failure returns false and fills `problem`.
bool read_property(const PropertyInfo& info, const YAML::Node& node, PropertyValue& out,
                   ValueProblem& problem);

/// Appends the value as it follows "key: " in block YAML: scalars and flow
/// collections on the same line; a non-empty table as a block sequence of flow maps
/// at `indent` spaces.
void write_property(std::string& out, const PropertyInfo& info, const PropertyValue& value,
                    int indent);

}  // namespace ukms::io_detail
