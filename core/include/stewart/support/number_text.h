#pragma once
//! Numbers as the shortest text that reads back to the same double (std::to_chars): what every JSON and CSV
//! writer of the core prints ("0.1", "1e-05"), so a file read back gives the bits that were written.

#include <string>

namespace stewart {

//! The shortest text of `value` that reads back exactly ("0.1", "1e-05"); empty for NaN and infinity.
std::string formatNumber(double value);
//! formatNumber(value) appended to `out`, without a string of its own (the writers' inner loops).
void appendNumber(std::string& out, double value);

} // namespace stewart
