#pragma once

#include <string>

namespace frictune {

// Writes `content` to `path` whole or not at all: into a temporary file beside it,
// then renamed over it. Throws std::runtime_error naming the path on failure.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace frictune
