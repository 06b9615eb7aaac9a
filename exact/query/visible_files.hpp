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

// The parts of the above, for many queries of one scene (psp pvs --certify):
// the scene's text once, then the query and certificate of each target
// (`scene` left empty).
std::string visible_certificate_scene(const Scene& scene);
VisibleCertificateFiles visible_query_files(const Source& source, const std::vector<int>& target,
                                            const VisibleAnswer& answer);

// Writes them into dir (made when missing) together and atomically: all
// three appear, or none (and a directory this call made is removed again).
void write_visible_certificate(const std::string& dir, const VisibleCertificateFiles& files);

// The directory of `psp pvs --certify DIR` (docs/visible-certificate-format.md,
// "The PVS directory"):
//   scene.off                 once, the text of visible_certificate_scene
//   objects/K.pspquery        per object K: the query and answer of target =
//   objects/K.pspvcert        the object's faces, and its proof
// Shards of one PVS may write into one DIR.
//
// Writes dir/scene.off atomically (dir made when missing); a scene.off that
// is there already with the same text is left as it is, one with another
// text throws std::invalid_argument (the DIR holds another scene's PVS).
void write_pvs_scene(const std::string& dir, const std::string& scene_text);
// Writes object K's two files (making dir/objects) together and atomically.
void write_pvs_object(const std::string& dir, int object, const VisibleCertificateFiles& files);
// Removes object K's two files when they are there (an earlier run's proof
// must not stand for an answer this run could not certify).
void remove_pvs_object(const std::string& dir, int object);
// dir/objects/K.pspquery and dir/objects/K.pspvcert.
std::string pvs_query_path(const std::string& dir, int object);
std::string pvs_certificate_path(const std::string& dir, int object);

}  // namespace psp
