#pragma once
// Where Tether's own files are, found from the file this code runs in: the
// `tether` executable in <prefix>/bin, or the Lua module tether.so in
// <prefix>/lib/lua/5.4. The build tree has the same layout as an install
// prefix, so both work without configuration, and so does a prefix moved
// after install.
#include <filesystem>

namespace tether::layout {

std::filesystem::path prefix();
std::filesystem::path plugin_dir();          // <prefix>/lib/tether/plugins
std::filesystem::path script_library_dir();  // <prefix>/share/tether/scripts/lib

}  // namespace tether::layout
