#include "exact/query/pvs_cell_files.hpp"

#include "exact/core/atomic_file.hpp"
#include "exact/core/source.hpp"
#include "exact/core/version.hpp"

#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace psp {

namespace {

std::string point(const Point3& p) { return to_string(p.x) + ' ' + to_string(p.y) + ' ' + to_string(p.z); }

std::string object_stem(const std::string& dir, int cell, int object, int face) {
  return pvs_cell_dir(dir, cell) + "/objects/" + std::to_string(object) + ".face-" + std::to_string(face);
}

}  // namespace

std::string pvs_cell_text(const ViewCell& cell) {
  return std::string("PSPCELL 1.0\n") + kProducerComment + "lo " + point(cell.lo) + "\nhi " + point(cell.hi) +
         "\nend\n";
}

std::string pvs_cell_dir(const std::string& dir, int cell) { return dir + "/cells/" + std::to_string(cell); }
std::string pvs_cell_query_path(const std::string& dir, int cell, int object, int face) {
  return object_stem(dir, cell, object, face) + ".pspquery";
}
std::string pvs_cell_certificate_path(const std::string& dir, int cell, int object, int face) {
  return object_stem(dir, cell, object, face) + ".pspvcert";
}

void write_pvs_cell(const std::string& dir, int cell, const ViewCell& view_cell) {
  const std::string cdir = pvs_cell_dir(dir, cell), path = cdir + "/cell.pspcell", text = pvs_cell_text(view_cell);
  make_directories(cdir + "/objects");
  std::ifstream in(path, std::ios::binary);
  if (in) {
    std::ostringstream there;
    there << in.rdbuf();
    if (there.str() == text) return;  // another shard's, the same
    throw std::invalid_argument(path + ": holds another cell (the PVS of another grid is in " + dir + ")");
  }
  write_file_atomically(path, text);
}

std::vector<std::pair<int, VisibleCertificateFiles>> pvs_cell_object_files(const ViewCell& cell, const PvsEntry& e) {
  const auto faces = view_cell_faces(cell);
  std::vector<std::pair<int, VisibleCertificateFiles>> out;
  if (e.answer.visible) {
    if (e.source_face < 0 || e.source_face >= kCellFaces)
      throw std::logic_error("pvs cell files: a VISIBLE entry without its face");
    out.emplace_back(e.source_face, visible_query_files(make_source(faces[static_cast<size_t>(e.source_face)]),
                                                        e.faces, e.answer));
    return out;
  }
  if (e.face_answers.size() != static_cast<size_t>(kCellFaces))
    throw std::logic_error("pvs cell files: a HIDDEN entry without its six face answers (certify)");
  for (int f = 0; f < kCellFaces; ++f)
    out.emplace_back(f, visible_query_files(make_source(faces[static_cast<size_t>(f)]), e.faces,
                                            e.face_answers[static_cast<size_t>(f)]));
  return out;
}

void write_pvs_cell_object(const std::string& dir, int cell, int object,
                           const std::vector<std::pair<int, VisibleCertificateFiles>>& faces) {
  const std::string odir = pvs_cell_dir(dir, cell) + "/objects";
  make_directories(odir);
  std::vector<std::unique_ptr<TemporaryFile>> certs, queries;
  bool written[kCellFaces] = {};
  for (const auto& [f, files] : faces) {
    if (f < 0 || f >= kCellFaces || written[f]) throw std::logic_error("pvs cell files: a bad or repeated face");
    written[f] = true;
    certs.push_back(std::make_unique<TemporaryFile>(pvs_cell_certificate_path(dir, cell, object, f)));
    certs.back()->stream() << files.certificate;
    queries.push_back(std::make_unique<TemporaryFile>(pvs_cell_query_path(dir, cell, object, f)));
    queries.back()->stream() << files.query;
  }
  // The certificates first: the checker goes by the queries.
  std::vector<TemporaryFile*> all;
  for (auto& c : certs) all.push_back(c.get());
  for (auto& q : queries) all.push_back(q.get());
  commit_together(odir, all.data(), static_cast<int>(all.size()));
  for (int f = 0; f < kCellFaces; ++f)
    if (!written[f]) {
      ::unlink(pvs_cell_query_path(dir, cell, object, f).c_str());
      ::unlink(pvs_cell_certificate_path(dir, cell, object, f).c_str());
    }
}

void remove_pvs_cell_object(const std::string& dir, int cell, int object) {
  for (int f = 0; f < kCellFaces; ++f) {
    ::unlink(pvs_cell_query_path(dir, cell, object, f).c_str());
    ::unlink(pvs_cell_certificate_path(dir, cell, object, f).c_str());
  }
}

}  // namespace psp
