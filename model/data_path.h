#pragma once
// Where the programs find the project's data files: the COMAN model
// (model/coman/), its MJCF (mjcf/), the shipped stack files
// (controllers/config/) and the scenarios (scenarios/), each by its path
// relative to the repository root.
//
// An installed program (cmake --install) reads them from <prefix>/share/wbc,
// found from its own path (/proc/self/exe, <prefix>/bin/../share/wbc), so a
// prefix can be moved; a program in the build tree, which has no such
// directory next to it, reads them from the source tree it was built from.

#include <string>

namespace wbc::model {

// <prefix>/share/wbc for an installed program, else the source tree.
const std::string& DataDirectory();

// DataDirectory() + "/" + relative, e.g. DataPath("mjcf/coman_scene.xml").
std::string DataPath(const std::string& relative);

// The last line of a --help text that names files as <data>/...:
// "<data> is DIR\n".
std::string DataDirectoryLine();

}  // namespace wbc::model
