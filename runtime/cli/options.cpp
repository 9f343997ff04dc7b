#include "cli/options.h"

#include <cstdlib>

namespace tether::cli {

bool parse_options(const std::vector<std::string> &args, const std::vector<Option> &options,
                   std::vector<std::string> *positional, std::string *error) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        if (a.rfind("--", 0) != 0) {
            positional->push_back(a);
            continue;
        }
        const Option *found = nullptr;
        for (const Option &o : options)
            if (a == o.name) found = &o;
        if (!found) {
            *error = "unknown option " + a + "; options:\n" + describe_options(options);
            return false;
        }
        std::string value;
        if (found->value) {
            if (i + 1 >= args.size()) {
                *error = a + " needs " + found->value;
                return false;
            }
            value = args[++i];
        }
        std::string why;
        if (!found->take(value, &why)) {
            *error = a + (found->value ? " " + value : "") + ": " + why;
            return false;
        }
    }
    return true;
}

std::string describe_options(const std::vector<Option> &options) {
    std::string text;
    for (const Option &o : options) {
        std::string head = std::string("  ") + o.name + (o.value ? std::string(" ") + o.value : "");
        if (head.size() < 24) head.resize(24, ' ');
        text += head + " " + o.help + "\n";
    }
    return text;
}

bool parse_whole(const std::string &text, long long min, long long max, long long *out) {
    char *end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end || v < min || v > max) return false;
    *out = v;
    return true;
}

}  // namespace tether::cli
