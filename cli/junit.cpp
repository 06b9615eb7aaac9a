#include "cli/junit.hpp"

#include "exact/core/utf8.hpp"

#include <cstdio>
#include <map>

namespace psp::cli {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      const size_t n = utf8_length(s, i);
      // U+FFFE and U+FFFF are not XML characters either.
      const bool nonchar = n == 3 && c == 0xEF && static_cast<unsigned char>(s[i + 1]) == 0xBF &&
                           static_cast<unsigned char>(s[i + 2]) >= 0xBE;
      out += n && !nonchar ? s.substr(i, n) : std::string(kReplacementCharacter);
      i += n ? n : 1;
      continue;
    }
    ++i;
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': out += "&#9;"; break;   // kept exactly, also in attributes
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default: out += c < 0x20 || c == 0x7F ? std::string(kReplacementCharacter) : std::string(1, static_cast<char>(c));
    }
  }
  return out;
}

namespace {

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", s < 0 ? 0.0 : s);
  return b;
}

struct Suite {
  std::vector<const JunitCase*> cases;
  long failures = 0;
  double seconds = 0;
};

}  // namespace

std::string junit_xml(const std::string& name, const std::vector<JunitCase>& cases) {
  std::vector<std::string> order;
  std::map<std::string, Suite> suites;
  long failures = 0;
  double total = 0;
  for (const auto& c : cases) {
    auto [it, fresh] = suites.try_emplace(c.suite);
    if (fresh) order.push_back(c.suite);
    it->second.cases.push_back(&c);
    it->second.failures += c.failed;
    it->second.seconds += c.seconds;
    failures += c.failed;
    total += c.seconds;
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"" + xml_escape(name) + "\" tests=\"" + std::to_string(cases.size()) +
       "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\" time=\"" + seconds(total) + "\">\n";
  for (const auto& sname : order) {
    const Suite& s = suites[sname];
    x += "  <testsuite name=\"" + xml_escape(sname) + "\" tests=\"" + std::to_string(s.cases.size()) +
         "\" failures=\"" + std::to_string(s.failures) + "\" errors=\"0\" skipped=\"0\" time=\"" +
         seconds(s.seconds) + "\">\n";
    for (const JunitCase* c : s.cases) {
      x += "    <testcase classname=\"" + xml_escape(c->suite) + "\" name=\"" + xml_escape(c->name) +
           "\" time=\"" + seconds(c->seconds) + "\"";
      if (!c->failed && c->system_out.empty()) {
        x += "/>\n";
        continue;
      }
      x += ">\n";
      if (c->failed)
        x += "      <failure type=\"" + xml_escape(c->failure_type) + "\" message=\"" +
             xml_escape(c->failure_message) + "\">" + xml_escape(c->failure_text) + "</failure>\n";
      if (!c->system_out.empty()) x += "      <system-out>" + xml_escape(c->system_out) + "</system-out>\n";
      x += "    </testcase>\n";
    }
    x += "  </testsuite>\n";
  }
  return x + "</testsuites>\n";
}

}  // namespace psp::cli
