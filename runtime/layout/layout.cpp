#include "layout/layout.h"

#include <dlfcn.h>
#include <link.h>

namespace fs = std::filesystem;

namespace tether::layout {

namespace {

// The directories below come from CMake (TETHER_*_DIR_REL), so the layout is
// written down once. From a directory such as lib/lua/5.4 back to the prefix
// is one ".." per component.
fs::path up_from(const fs::path &relative_dir) {
    fs::path up;
    for (const fs::path &part : relative_dir)
        if (!part.empty() && part != ".") up /= "..";
    return up;
}

}  // namespace

fs::path prefix() {
    // dladdr1 tells the shared object this function was linked into; the
    // main program's link map has an empty name, and /proc/self/exe is the
    // reliable path for it (dladdr would give argv[0]).
    Dl_info info;
    link_map *map = nullptr;
    const bool found = dladdr1(reinterpret_cast<void *>(&prefix), &info, reinterpret_cast<void **>(&map),
                               RTLD_DL_LINKMAP) != 0;
    std::error_code ec;
    if (found && map && map->l_name && map->l_name[0]) {
        const fs::path module = fs::weakly_canonical(map->l_name, ec);
        return (module.parent_path() / up_from(TETHER_LUA_DIR_REL)).lexically_normal();
    }
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return (exe.parent_path() / up_from(TETHER_BIN_DIR_REL)).lexically_normal();
}

fs::path plugin_dir() { return (prefix() / TETHER_PLUGIN_DIR_REL).lexically_normal(); }

fs::path script_library_dir() { return (prefix() / TETHER_SCRIPT_DIR_REL / "lib").lexically_normal(); }

}  // namespace tether::layout
