// Where sticky finds its data (models/ and scenarios/), so an installed binary
// does not need the source tree. In order, the first that is set or exists:
//   1. setDataDir() (the --data-dir option),
//   2. the STICKY_DATA environment variable,
//   3. <executable's folder>/../share/sticky, if it holds models/ (an install made
//      with `cmake --install`, wherever it was moved),
//   4. the source tree the binary was built from (STICKY_SOURCE_DIR).
#pragma once

#include <string>

namespace sticky {

// The data folder, chosen as above (no trailing slash).
std::string dataDir();
// Overrides the choice (empty: back to the default order).
void setDataDir(const std::string& dir);
// dataDir() + "/" + relative.
std::string dataPath(const std::string& relative);

}  // namespace sticky
