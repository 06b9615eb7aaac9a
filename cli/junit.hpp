// JUnit XML for CI systems (the de-facto format of Jenkins, GitLab, GitHub
// test reporters): one <testsuite> per group, one <testcase> per case, a
// <failure> for each failed case. Always well-formed XML 1.0, whatever bytes
// the messages hold.
#pragma once

#include <string>
#include <vector>

namespace psp::cli {

struct JunitCase {
  std::string suite;    // the <testsuite> it belongs to (in first-seen order)
  std::string name;
  double seconds = 0;
  bool failed = false;
  std::string failure_type, failure_message, failure_text;
  std::string system_out;  // notes that are not failures
};

// <testsuites name=NAME tests= failures= ...> holding the cases' suites.
std::string junit_xml(const std::string& name, const std::vector<JunitCase>& cases);

// Text for an XML attribute or element: markup escaped, characters XML 1.0
// forbids (control characters, malformed UTF-8) replaced by U+FFFD.
std::string xml_escape(const std::string& s);

}  // namespace psp::cli
