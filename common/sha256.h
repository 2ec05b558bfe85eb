#pragma once
// SHA-256 (FIPS 180-4) of files and strings, as lowercase hex: what identifies a model file, a
// detector script or the binary in a run folder's provenance.

#include <string>

namespace nasgrasp {

/// The SHA-256 of `data` as 64 lowercase hex digits.
std::string Sha256Hex(const std::string& data);

/// The SHA-256 of the file's bytes. @throws std::runtime_error naming the file when it cannot be read.
std::string Sha256OfFile(const std::string& path);

}  // namespace nasgrasp
