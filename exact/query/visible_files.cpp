#include "exact/query/visible_files.hpp"

#include "exact/core/atomic_file.hpp"
#include "exact/core/version.hpp"

#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace psp {

namespace {

// The lines both files begin with: the query, checked against each other.
std::string header(const Source& source, const std::vector<int>& target, bool visible) {
  std::ostringstream out;
  out << "source " << to_string(source) << "\ntarget " << target.size();
  for (const int f : target) out << ' ' << f;
  out << "\nanswer " << (visible ? "VISIBLE" : "HIDDEN") << '\n';
  return out.str();
}

// A body with a cut target face or a tie is format 1.1; one without, 1.0 as ever.
bool has_cuts(const std::string& body) {
  return body.rfind("cut ", 0) == 0 || body.find("\ncut ") != std::string::npos || body.find(" tie\n") != std::string::npos;
}

std::string point(const Point3& p) { return to_string(p.x) + ' ' + to_string(p.y) + ' ' + to_string(p.z); }

}  // namespace

std::string visible_certificate_scene(const Scene& scene) {
  // Without the query comments: the checker takes the query from
  // query.pspquery, and a hint the search's scene outgrew (a --target
  // polygon added to it) must not make the file unreadable.
  Scene plain = scene;
  plain.source_hint.reset();
  plain.target_hint.reset();
  plain.objects_hint.reset();
  return to_off_shared(plain);  // a mesh's points once: the checker reads a third of the numbers
}

VisibleCertificateFiles visible_query_files(const Source& source, const std::vector<int>& target,
                                            const VisibleAnswer& answer) {
  VisibleCertificateFiles f;
  const std::string h = header(source, target, answer.visible);
  f.query = std::string("PSPQUERY 1.0\n") + kProducerComment + h + "end\n";
  const bool cuts = !answer.visible && has_cuts(answer.certificate);
  f.certificate = std::string(cuts ? "PSPVCERT 1.1\n" : "PSPVCERT 1.0\n") + kProducerComment + h;
  if (answer.visible) {
    if (!answer.witness) throw std::logic_error("visible certificate: a VISIBLE answer without a witness");
    f.certificate += "witness " + std::to_string(answer.witness_face) + ' ' + point(answer.witness->first) + ' ' +
                     point(answer.witness->second) + '\n';
  } else {
    f.certificate += answer.certificate;  // no tree when no target face reaches beyond the source
  }
  f.certificate += "end\n";
  return f;
}

VisibleCertificateFiles visible_certificate_files(const Scene& scene, const Source& source,
                                                  const std::vector<int>& target, const VisibleAnswer& answer) {
  VisibleCertificateFiles f = visible_query_files(source, target, answer);
  f.scene = visible_certificate_scene(scene);
  return f;
}

void write_visible_certificate(const std::string& dir, const VisibleCertificateFiles& files) {
  struct stat st;
  const bool made = ::stat(dir.c_str(), &st) != 0;
  make_directories(dir);
  try {
    TemporaryFile scene(dir + "/scene.off"), query(dir + "/query.pspquery"), cert(dir + "/certificate.pspvcert");
    scene.stream() << files.scene;
    query.stream() << files.query;
    cert.stream() << files.certificate;
    TemporaryFile* const all[] = {&scene, &query, &cert};
    commit_together(dir, all, 3);
  } catch (...) {
    if (made) ::rmdir(dir.c_str());
    throw;
  }
}

namespace {

// The whole file, or nothing when it cannot be opened.
std::optional<std::string> read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return text.str();
}

}  // namespace

std::string pvs_query_path(const std::string& dir, int object) {
  return dir + "/objects/" + std::to_string(object) + ".pspquery";
}
std::string pvs_certificate_path(const std::string& dir, int object) {
  return dir + "/objects/" + std::to_string(object) + ".pspvcert";
}

void write_pvs_scene(const std::string& dir, const std::string& scene_text) {
  make_directories(dir);
  const std::string path = dir + "/scene.off";
  if (const auto there = read_whole(path)) {
    if (*there == scene_text) return;  // another shard's, the same
    throw std::invalid_argument(path + ": holds another scene (the PVS of another scene is in " + dir + ")");
  }
  // Two shards starting together may both write it: the same text, renamed
  // over each other whole.
  write_file_atomically(path, scene_text);
}

void write_pvs_object(const std::string& dir, int object, const VisibleCertificateFiles& files) {
  make_directories(dir + "/objects");
  TemporaryFile cert(pvs_certificate_path(dir, object)), query(pvs_query_path(dir, object));
  query.stream() << files.query;
  cert.stream() << files.certificate;
  // The certificate first: `psp check --pvs` goes by the queries, so even a
  // crash between the renames leaves no query without its certificate.
  TemporaryFile* const both[] = {&cert, &query};
  commit_together(dir + "/objects", both, 2);
}

void remove_pvs_object(const std::string& dir, int object) {
  ::unlink(pvs_query_path(dir, object).c_str());
  ::unlink(pvs_certificate_path(dir, object).c_str());
}

}  // namespace psp
