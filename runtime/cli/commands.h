#pragma once
// The subcommands of the `tether` executable; each returns the exit status.
#include <string>
#include <vector>

namespace tether::cli {

using Arguments = std::vector<std::string>;

int run_command(const Arguments &args);      // tether run SCENE.lua ...
int test_command(const Arguments &args);     // tether test [PATH...]
int plugins_command(const Arguments &args);  // tether plugins
int bench_command(const Arguments &args);    // tether bench [--quick] ...

}  // namespace tether::cli
