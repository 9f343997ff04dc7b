#include "cli/commands.h"
#include "cli/junit_report.h"
#include "cli/options.h"
#include "cli/policy_options.h"
#include "cli/shard.h"
#include "lua/lua_host.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;

namespace tether::cli {

namespace {

struct TestOptions {
    std::vector<std::string> paths;
    std::string junit;
    Shard shard;
    lua::ScriptPolicy policy{.timeout_seconds = kTestTimeoutSeconds, .max_memory_bytes = kTestMaxMemoryBytes};
};

std::vector<Option> test_options(TestOptions *o) {
    std::vector<Option> options = {
        {"--junit", "FILE.xml", "also write the results as JUnit XML",
         [o](const std::string &v, std::string *) { return o->junit = v, true; }},
        {"--shard", "I/N", "run only piece I of N deterministic pieces of the files (0 <= I < N)",
         [o](const std::string &v, std::string *why) { return parse_shard(v, &o->shard, why); }},
    };
    // Defaults here: --timeout 300 (per file) and --max-memory 1024.
    for (Option &r : policy_options(&o->policy)) options.push_back(std::move(r));
    return options;
}

// The *_test.lua files below each directory (sorted), and each file named.
bool find_files(const std::vector<std::string> &paths, std::vector<std::string> *files, std::string *error) {
    for (const std::string &a : paths.empty() ? std::vector<std::string>{"tests"} : paths) {
        std::error_code ec;
        if (fs::is_directory(a, ec)) {
            std::vector<std::string> found;
            for (const auto &e : fs::recursive_directory_iterator(a, ec))
                if (e.is_regular_file() && e.path().filename().string().ends_with("_test.lua"))
                    found.push_back(e.path().string());
            std::sort(found.begin(), found.end());
            files->insert(files->end(), found.begin(), found.end());
        } else if (fs::is_regular_file(a, ec)) {
            files->push_back(a);
        } else {
            return *error = "no such file or directory: " + a, false;
        }
    }
    if (files->empty()) return *error = "no *_test.lua files found", false;
    return true;
}

}  // namespace

int test_command(const Arguments &args) {
    TestOptions o;
    std::vector<std::string> all;
    std::string error;
    if (!parse_options(args, test_options(&o), &o.paths, &error) || !find_files(o.paths, &all, &error)) {
        std::cerr << "tether test: " << error << "\n";
        return 2;
    }
    // Opened first, so a report that cannot be written stops the run early.
    std::ofstream junit;
    if (!o.junit.empty()) {
        junit.open(o.junit);
        if (!junit) {
            std::cerr << "tether test: --junit " << o.junit << ": cannot write this file\n";
            return 2;
        }
    }
    const std::vector<std::string> files = take_shard(all, o.shard);
    if (o.shard.count > 1)
        std::cout << "shard " << o.shard.index << "/" << o.shard.count << ": " << files.size() << " of "
                  << all.size() << " files\n";

    PluginCatalog catalog(PluginCatalog::default_directories());
    std::vector<FileReport> reports;
    int passed = 0, failed = 0;
    for (const std::string &file : files) {
        const auto start = std::chrono::steady_clock::now();
        lua::LuaHost host(catalog, {}, o.policy);  // a fresh state per file: files don't leak into each other
        FileReport report{file, host.run_tests(file)};
        report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        for (const lua::CaseResult &c : report.cases) ++(c.passed ? passed : failed);
        reports.push_back(std::move(report));
    }
    std::cout << passed << " passed, " << failed << " failed\n";
    if (junit.is_open()) {
        junit << junit_xml(reports);
        junit.close();
        if (!junit) {
            std::cerr << "tether test: --junit " << o.junit << ": writing failed\n";
            return 2;
        }
    }
    return failed ? 1 : 0;
}

}  // namespace tether::cli
