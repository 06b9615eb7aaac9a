// Helpers of the visible-certificate tests: certify an answer, check the
// files as `psp check --visible` reads them, edit a file line by line.
#pragma once

#include "checker/visible_check.hpp"
#include "exact/query/visible.hpp"
#include "exact/query/visible_files.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace psp::test {

struct Certified {
  VisibleAnswer answer;
  VisibleCertificateFiles files;
};

inline Certified certify(const Scene& scene, const Source& source, const std::vector<int>& target,
                         VisibleOptions o = {}) {
  o.certify = true;
  Certified c;
  c.answer = visible_from(scene, source, target, o);
  c.files = visible_certificate_files(scene, source, target, c.answer);
  return c;
}

// The checker on the three texts, the scene read back from its OFF text.
inline check::Verdict check_files(const VisibleCertificateFiles& f) {
  const Scene scene = parse_off(f.scene, "scene.off");
  std::istringstream q(f.query), c(f.certificate);
  return check::check_visible(scene, q, "query.pspquery", c, "certificate.pspvcert");
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

inline std::string text_of(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

inline std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

inline std::string joined(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
  return s;
}

// The index of the first line starting with `prefix` at or after `from`, or -1.
inline long find_line(const std::vector<std::string>& lines, const std::string& prefix, size_t from = 0) {
  for (size_t i = from; i < lines.size(); ++i)
    if (lines[i].rfind(prefix, 0) == 0) return static_cast<long>(i);
  return -1;
}

}  // namespace psp::test
