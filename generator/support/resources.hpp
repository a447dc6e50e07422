// Where the mbgen executable finds what it ships: templates/, models/ and
// data/ under one folder, found relative to the executable itself, so an
// installed prefix can be moved and no path of the build machine is compiled in.
#pragma once

#include <filesystem>
#include <stdexcept>

namespace mbgen {

/// No data folder was found; the message lists where mbgen looked.
class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief mbgen's data folder, holding templates/, models/ and data/.
/// $MBGEN_DATA_DIR when set; else, for the running executable's folder E,
/// E/../share/mbgen (an installed prefix: P/bin/mbgen, P/share/mbgen) or
/// E/share/mbgen (the build tree, whose share/mbgen links to the sources).
/// \throw ResourceError naming the folders tried
std::filesystem::path data_dir();

}  // namespace mbgen
