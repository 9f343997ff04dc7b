#include "cli/junit_report.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace tether::cli {

namespace {

constexpr const char *replacement = "\xEF\xBF\xBD";  // U+FFFD

// Length of the valid UTF-8 sequence at s[i], or 0.
size_t utf8_length(const std::string &s, size_t i) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > s.size()) return 0;
    uint32_t code = n == 1 ? c : c & (0x7F >> n);
    for (size_t k = 1; k < n; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        code = code << 6 | (byte(i + k) & 0x3F);
    }
    static constexpr uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    const bool allowed = code >= smallest[n] && code <= 0x10FFFF && !(code >= 0xD800 && code <= 0xDFFF) &&
                         code != 0xFFFE && code != 0xFFFF;
    return allowed ? n : 0;
}

std::string attr(const std::string &s) { return "\"" + xml_text(s) + "\""; }

std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", s);
    return buf;
}

// "tests/scenes/rope_test.lua" → "tests.scenes.rope_test": CI systems read
// dots in a classname as packages.
std::string classname(std::string file) {
    if (file.ends_with(".lua")) file.resize(file.size() - 4);
    while (file.starts_with("./")) file.erase(0, 2);
    std::replace(file.begin(), file.end(), '/', '.');
    return file;
}

std::string first_line(const std::string &s) { return s.substr(0, s.find('\n')); }

}  // namespace

std::string xml_text(const std::string &s) {
    std::string out;
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        const size_t n = utf8_length(s, i);
        if (n == 0 || (c < 0x20 && c != '\t' && c != '\n' && c != '\r')) {
            out += replacement;
            ++i;
            continue;
        }
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\n': out += "&#10;"; break;  // kept through attribute-value normalisation
        case '\r': out += "&#13;"; break;
        case '\t': out += "&#9;"; break;
        default: out.append(s, i, n);
        }
        i += n;
    }
    return out;
}

std::string junit_xml(const std::vector<FileReport> &files) {
    size_t tests = 0, failures = 0, errors = 0;
    double total = 0;
    std::string suites;
    for (const FileReport &f : files) {
        size_t file_failures = 0, file_errors = 0;
        std::string cases;
        for (const lua::CaseResult &c : f.cases) {
            const bool whole_file = c.name.empty();
            cases += "    <testcase classname=" + attr(classname(f.file)) +
                     " name=" + attr(whole_file ? "(file)" : c.name) + " time=\"" + seconds(c.ms / 1000) + "\"";
            if (c.passed) {
                cases += "/>\n";
                continue;
            }
            const char *tag = whole_file ? "error" : "failure";
            (whole_file ? file_errors : file_failures)++;
            cases += ">\n      <" + std::string(tag) + " message=" + attr(first_line(c.message)) + ">" +
                     xml_text(c.message) + "</" + tag + ">\n    </testcase>\n";
        }
        suites += "  <testsuite name=" + attr(f.file) + " tests=\"" + std::to_string(f.cases.size()) +
                  "\" failures=\"" + std::to_string(file_failures) + "\" errors=\"" + std::to_string(file_errors) +
                  "\" time=\"" + seconds(f.seconds) + "\">\n" + cases + "  </testsuite>\n";
        tests += f.cases.size(), failures += file_failures, errors += file_errors, total += f.seconds;
    }
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"tether test\" tests=\"" +
           std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
           std::to_string(errors) + "\" time=\"" + seconds(total) + "\">\n" + suites + "</testsuites>\n";
}

}  // namespace tether::cli
