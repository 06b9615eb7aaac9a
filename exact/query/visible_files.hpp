// The files of `psp visible --certify DIR` (docs/visible-certificate-format.md):
//   scene.off             the scene as the search saw it (OFF, exact)
//   query.pspquery        the source, the target faces and the answer
//   certificate.pspvcert  the same three, then the proof: the partition
//                         trees of a HIDDEN answer or the witness of a
//                         VISIBLE one
// `psp check --visible DIR` reads them with the independent checker.
#pragma once

#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"
#include "exact/query/visible.hpp"

#include <string>
#include <vector>

namespace psp {

struct VisibleCertificateFiles {
  std::string scene, query, certificate;
};

// The three texts, for an answer of a search with VisibleOptions::certify
// (throws std::logic_error for a VISIBLE answer without a witness).
VisibleCertificateFiles visible_certificate_files(const Scene& scene, const Source& source,
                                                  const std::vector<int>& target, const VisibleAnswer& answer);

// Writes them into dir (made when missing) together and atomically: all
// three appear, or none (and a directory this call made is removed again).
void write_visible_certificate(const std::string& dir, const VisibleCertificateFiles& files);

}  // namespace psp
