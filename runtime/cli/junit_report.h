#pragma once
// JUnit XML, the test report CI systems read: one <testsuite> per scene-test
// file, one <testcase> per case; a failed check is a <failure>, a file that
// fails as a whole (does not load, declares no cases) an <error>.
#include "lua/lua_host.h"

#include <string>
#include <vector>

namespace tether::cli {

struct FileReport {
    std::string file;
    std::vector<lua::CaseResult> cases;
    double seconds = 0;  // wall time of the whole file
};

std::string junit_xml(const std::vector<FileReport> &files);

// Any byte string as XML 1.0 character data: markup escaped, characters XML
// forbids and invalid UTF-8 replaced by U+FFFD, so the report always parses.
std::string xml_text(const std::string &s);

}  // namespace tether::cli
