#pragma once
// Where the shipped data folders (robots/, objects/, experiments/) are found.

#include <string>

namespace nasgrasp {

/// The source tree's root: $NASGRASP_ROOT when set, else the path compiled in at build time.
std::string SourceRoot();

/// SourceRoot() + "/" + relative.
std::string DataPath(const std::string& relative);

}  // namespace nasgrasp
