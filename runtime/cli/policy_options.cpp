#include "cli/policy_options.h"

#include <cmath>
#include <cstdlib>

namespace tether::cli {

std::vector<Option> policy_options(lua::ScriptPolicy *p) {
    return {
        {"--unsafe", nullptr, "run scripts with the whole standard library (os.execute, io.popen, C modules, "
                              "debug, writing anywhere)",
         [p](const std::string &, std::string *) { return p->unsafe = true; }},
        {"--allow-write", "DIR", "let scripts write files below DIR too (default: only below the current "
                                 "directory); repeatable",
         [p](const std::string &v, std::string *) {
             if (p->writable.empty()) p->writable.push_back(std::filesystem::current_path());
             return p->writable.push_back(v), true;
         }},
        {"--timeout", "SECONDS", "stop scripts that run longer (wall clock; 0: no limit)",
         [p](const std::string &v, std::string *why) {
             char *end = nullptr;
             const double s = std::strtod(v.c_str(), &end);
             if (v.empty() || *end || !(s >= 0) || !std::isfinite(s)) return *why = "expected seconds >= 0", false;
             return p->timeout_seconds = s, true;
         }},
        {"--max-memory", "MB", "cap the memory scripts' Lua state may hold (0: no limit)",
         [p](const std::string &v, std::string *why) {
             long long mb;
             if (!parse_whole(v, 0, 1LL << 30, &mb)) return *why = "expected a whole number of MB >= 0", false;
             return p->max_memory_bytes = size_t(mb) << 20, true;
         }},
    };
}

}  // namespace tether::cli
