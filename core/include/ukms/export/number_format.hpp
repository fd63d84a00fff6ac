#pragma once
// Numbers as robot languages want them: fixed point, '.' as the decimal separator
// whatever the locale, and never "-0.000".

#include <string>

namespace ukms {

/// `value` with exactly `decimals` digits after the point (0..12). A value that
/// rounds to zero prints without a sign. `value` must be finite.
std::string fixed(double value, int decimals);
/// The same, appended to `out` (no allocation in the common case).
void append_fixed(std::string& out, double value, int decimals);
/// Right-aligned in a field of `width` characters (longer numbers are not cut).
std::string fixed_width(double value, int decimals, int width);

}  // namespace ukms
