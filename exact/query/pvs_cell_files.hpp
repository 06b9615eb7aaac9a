// The directory of `psp pvs --cells ... --certify DIR`
// (docs/visible-certificate-format.md, "View cells"):
//   scene.off                              once, as for one source
//   cells/C/cell.pspcell                   cell C (grid order): its corners lo, hi
//   cells/C/objects/K.face-F.pspquery      per object K: the query and proof of
//   cells/C/objects/K.face-F.pspvcert      face F (0..5: -x, +x, -y, +y, -z, +z;
//                                          view_cell_faces) -- the one face of
//                                          a VISIBLE answer, all six of a HIDDEN one
// `psp check --pvs DIR` derives the faces from cell.pspcell itself. Shards
// of one grid may write into one DIR.
#pragma once

#include "exact/core/query_scenes.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/visible_files.hpp"

#include <string>
#include <utility>
#include <vector>

namespace psp {

constexpr int kCellFaces = 6;

// The text of cell.pspcell: "PSPCELL 1.0", "lo x y z", "hi x y z", "end".
std::string pvs_cell_text(const ViewCell& cell);

// Writes dir/cells/C/cell.pspcell atomically (directories made when
// missing); one there already with the same text is left as it is, one with
// another text throws std::invalid_argument (DIR holds another grid).
void write_pvs_cell(const std::string& dir, int cell, const ViewCell& view_cell);

// The face files of an entry of pvs(..., cell, ...) answered with
// VisibleOptions::certify: (F, files) for the face that saw a VISIBLE
// object, or for each of the six faces of a HIDDEN one. Throws
// std::logic_error for a HIDDEN entry without its six face answers.
std::vector<std::pair<int, VisibleCertificateFiles>> pvs_cell_object_files(const ViewCell& cell, const PvsEntry& entry);

// Writes object K's face files of cell C together and atomically (each
// certificate before its query), then removes the files of its other faces
// (an earlier run's).
void write_pvs_cell_object(const std::string& dir, int cell, int object,
                           const std::vector<std::pair<int, VisibleCertificateFiles>>& faces);
// Removes every face file of object K in cell C that is there.
void remove_pvs_cell_object(const std::string& dir, int cell, int object);

std::string pvs_cell_dir(const std::string& dir, int cell);  // dir/cells/C
std::string pvs_cell_query_path(const std::string& dir, int cell, int object, int face);
std::string pvs_cell_certificate_path(const std::string& dir, int cell, int object, int face);

}  // namespace psp
