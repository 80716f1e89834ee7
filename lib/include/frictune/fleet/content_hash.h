#pragma once

#include <cstdint>
#include <string>

namespace frictune {

// A 64-bit FNV-1a hash of `content`, as 16 lower-case hex digits. It tells a changed log
// from an unchanged one; it is not a cryptographic digest.
std::string ContentHash(const std::string& content);

}  // namespace frictune
