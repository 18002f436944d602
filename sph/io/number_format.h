// Text formatting of floating-point numbers for the output files.
#pragma once

#include <string>

namespace floatsph {

// Appends the shortest decimal text that reads back (strtod) to exactly `v`.
// NaN is written as "nan", infinities as "inf" / "-inf".
void append_double(std::string& out, double v);

// The same, returned as a new string.
std::string format_double(double v);

}  // namespace floatsph
