#include "exact/query/visible_files.hpp"

#include "exact/core/atomic_file.hpp"
#include "exact/core/version.hpp"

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

std::string point(const Point3& p) { return to_string(p.x) + ' ' + to_string(p.y) + ' ' + to_string(p.z); }

}  // namespace

VisibleCertificateFiles visible_certificate_files(const Scene& scene, const Source& source,
                                                  const std::vector<int>& target, const VisibleAnswer& answer) {
  VisibleCertificateFiles f;
  // Without the query comments: the checker takes the query from
  // query.pspquery, and a hint the search's scene outgrew (a --target
  // polygon added to it) must not make the file unreadable.
  Scene plain = scene;
  plain.source_hint.reset();
  plain.target_hint.reset();
  plain.objects_hint.reset();
  f.scene = to_off(plain);
  const std::string h = header(source, target, answer.visible);
  f.query = std::string("PSPQUERY 1.0\n") + kProducerComment + h + "end\n";
  f.certificate = std::string("PSPVCERT 1.0\n") + kProducerComment + h;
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

}  // namespace psp
