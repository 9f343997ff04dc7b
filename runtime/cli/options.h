#pragma once
// Table-driven command-line options: a command lists its options, each with
// the handler that takes its value, so adding one is adding one row.
#include <functional>
#include <string>
#include <vector>

namespace tether::cli {

struct Option {
    const char *name;  // "--steps"
    const char *value; // what it takes, e.g. "N"; nullptr for a flag
    const char *help;
    // Takes the value (empty for a flag); returns false with *error set when it is bad.
    std::function<bool(const std::string &value, std::string *error)> take;
};

// Parses args against options; words not starting with "--" go to positional.
bool parse_options(const std::vector<std::string> &args, const std::vector<Option> &options,
                   std::vector<std::string> *positional, std::string *error);

// "  --steps N   step count (default 600)" lines, for usage text.
std::string describe_options(const std::vector<Option> &options);

// Parses a whole number in [min, max].
bool parse_whole(const std::string &text, long long min, long long max, long long *out);

}  // namespace tether::cli
