#include "frictune/fleet/content_hash.h"

#include <cstdio>

namespace frictune {

std::string ContentHash(const std::string& content) {
  // FNV-1a, 64 bits: offset basis and prime of the published definition.
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char byte : content) {
    hash ^= byte;
    hash *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace frictune
