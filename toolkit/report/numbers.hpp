#pragma once
// How the report spells numbers. Every figure goes through these, so the same document always gives
// the same bytes (fmt's formatting is exact and locale-free) and a column's figures line up.

#include <string>

namespace sharp::report {

// At most `digits` significant digits (no trailing zeros), positional for everyday magnitudes,
// scientific outside them.
std::string significant(double x, int digits = 4);
// A fixed number of decimals; never "-0.00".
std::string fixed(double x, int decimals);
// The shortest text that reads back as the same double (for CSV and other tools).
std::string exact(double x);
void append_exact(std::string& out, double x);  // the same, appended (for long columns)
// part / whole as "12.3%"; "-" when whole is zero.
std::string percent(double part, double whole);

}  // namespace sharp::report
