// Checking a from-region answer (SPEC §8, issue 12): `psp check --visible
// DIR` reads DIR/scene.off, DIR/query.pspquery and DIR/certificate.pspvcert
// (docs/visible-certificate-format.md) and verifies the answer from the
// scene alone: a VISIBLE answer by its witness segment, a HIDDEN one by the
// partition trees of every target face and crossing direction, leaf by
// leaf (checker/visible_leaves.hpp). Independent of the solver: it shares
// exact/core only (the source's header and the clipping beyond its plane).
#pragma once

#include "checker/checker.hpp"

#include <istream>
#include <string>
#include <vector>

namespace psp::check {

// The files of a certificate directory, by name.
constexpr const char* kVisibleScene = "scene.off";
constexpr const char* kVisibleQuery = "query.pspquery";
constexpr const char* kVisibleCertificate = "certificate.pspvcert";

// Checks the query and its certificate against the scene. Never throws on
// bad input: a malformed file is a rejection (Verdict::malformed).
Verdict check_visible(const Scene& scene, std::istream& query, const std::string& query_name, std::istream& certificate,
                      const std::string& certificate_name, double time_limit = 0);

// What the query file states, as the checker read it.
struct VisibleQuery {
  Source source;
  std::vector<int> target;
  bool visible = false;
};
// The bounds on cut facts (docs/visible-certificate-format.md): a file past
// them is rejected. Lower values only for tests, which reach them on small
// files (100,000 honest cuts need 100,001 proven pieces).
struct VisibleCheckLimits {
  long max_cut_depth = 1000;  // cuts above any piece
  long max_cuts = 100000;     // cuts in the file
};

// The same, also handing back the query once it is read (*query is set
// before the certificate is read; the caller takes it only when verified).
Verdict check_visible(const Scene& scene, std::istream& query, const std::string& query_name, std::istream& certificate,
                      const std::string& certificate_name, double time_limit, VisibleQuery* read_query,
                      const VisibleCheckLimits& limits = {});

// The same from a directory (a missing or unreadable file: malformed).
Verdict check_visible_dir(const std::string& dir, double time_limit = 0);

}  // namespace psp::check
