#pragma once
//! SHA-256 (FIPS 180-4) of a byte string, for the report's record of which design file it was made from.
//! No Debian C++ library the core already uses offers one; this is the plain algorithm.
#include <string>
#include <string_view>

namespace stewart::report {

//! The SHA-256 digest of `bytes` as 64 lowercase hexadecimal digits.
std::string sha256Hex(std::string_view bytes);

} // namespace stewart::report
