#include "cli/commands.h"
#include "lua/lua_host.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace tether::cli {

int test_command(const Arguments &args) {
    std::vector<std::string> files;
    for (const std::string &a : args.empty() ? Arguments{"tests"} : args) {
        std::error_code ec;
        if (fs::is_directory(a, ec)) {
            std::vector<std::string> found;
            for (const auto &e : fs::recursive_directory_iterator(a, ec))
                if (e.is_regular_file() && e.path().filename().string().ends_with("_test.lua"))
                    found.push_back(e.path().string());
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        } else if (fs::is_regular_file(a, ec)) {
            files.push_back(a);
        } else {
            std::cerr << "tether test: no such file or directory: " << a << "\n";
            return 2;
        }
    }
    PluginCatalog catalog(PluginCatalog::default_directories());
    int passed = 0, failed = 0;
    for (const std::string &file : files) {
        lua::LuaHost host(catalog, {});  // a fresh state per file: files don't leak into each other
        host.run_tests(file, &passed, &failed);
    }
    std::cout << passed << " passed, " << failed << " failed\n";
    return failed || files.empty() ? 1 : 0;
}

}  // namespace tether::cli
