// A certified PVS (psp pvs --certify DIR; docs/visible-certificate-format.md,
// "The PVS directory"): the answered hook sees every entry once, also on
// several threads, and may drop its proof; the per-object files are
// psp visible's; shards share one scene.off and a DIR of another scene is
// refused; check_pvs_dir verifies the whole, names a tampered object and
// calls a directory without objects malformed.
#include "support.hpp"

#include "checker/pvs_check.hpp"
#include "exact/core/query_scenes.hpp"
#include "exact/core/source.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/pvs_certify.hpp"
#include "exact/query/visible_files.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

using namespace psp;

namespace {

std::string temporary_directory() { return test::temporary_directory("psp-pvs-cert"); }
using test::file_text;

// Certifies the shard's objects into dir as `psp pvs --certify` does (the
// one PvsCertifier of the command, the API and Python).
long certify_into(const std::string& dir, const QueryScene& q, int shard, int shards, int jobs) {
  const Source s = make_source(q.source);
  PvsOptions o;
  o.visible.certify = true;
  o.shard = shard, o.shards = shards, o.jobs = jobs;
  PvsCertifier certifier(dir, q.scene);
  o.answered = certifier.for_source(s);
  const PvsResult r = pvs(q.scene, s, scene_objects(q.scene), o);
  for (const auto& e : r.entries) CHECK(e.answer.certificate.empty());
  CHECK(certifier.uncertified().empty());
  CHECK(certifier.written() == static_cast<long>(r.entries.size()));
  return certifier.written();
}

}  // namespace

TEST_CASE("pvs certificate: shards into one DIR verify together; a tampered object is named", "[pvs][visible-cert]") {
  TerrainOptions t;
  t.cells = 3;
  const QueryScene q = terrain_scene(t);
  const std::string dir = temporary_directory();
  const long n = certify_into(dir, q, 0, 2, 1) + certify_into(dir, q, 1, 2, 2);
  REQUIRE(n == static_cast<long>(scene_objects(q.scene).size()));

  // Each object's files are those of psp visible for its faces.
  const Source s = make_source(q.source);
  VisibleOptions vo;
  vo.certify = true;
  const std::vector<int> faces = scene_objects(q.scene)[1];
  const VisibleCertificateFiles one = visible_certificate_files(q.scene, s, faces, visible_from(q.scene, s, faces, vo));
  CHECK(file_text(pvs_query_path(dir, 1)) == one.query);
  CHECK(file_text(pvs_certificate_path(dir, 1)) == one.certificate);
  CHECK(file_text(dir + "/scene.off") == one.scene);

  const check::PvsVerdict v = check::check_pvs_dir(dir);
  INFO(v.message);
  CHECK(v.verified);
  CHECK(v.visible + v.hidden == n);
  CHECK(v.visible > 0);
  CHECK(v.hidden > 0);

  // Another scene into the DIR: refused, the scene kept.
  TerrainOptions t4;
  t4.cells = 4;
  CHECK_THROWS_AS(write_pvs_scene(dir, visible_certificate_scene(terrain_scene(t4).scene)), std::invalid_argument);
  CHECK(file_text(dir + "/scene.off") == one.scene);

  // One object's answer flipped (both files): rejected, by name.
  for (const auto& path : {pvs_query_path(dir, 1), pvs_certificate_path(dir, 1)}) {
    std::string text = file_text(path);
    const bool was_visible = text.find("answer VISIBLE") != std::string::npos;
    const auto at = text.find(was_visible ? "answer VISIBLE" : "answer HIDDEN");
    text.replace(at, was_visible ? 14 : 13, was_visible ? "answer HIDDEN" : "answer VISIBLE");
    std::ofstream(path, std::ios::binary) << text;
  }
  const check::PvsVerdict bad = check::check_pvs_dir(dir);
  CHECK_FALSE(bad.verified);
  CHECK_FALSE(bad.malformed);
  REQUIRE(bad.rejected.size() == 1);
  CHECK(bad.rejected[0].file == "objects/1.pspquery");
  CHECK(bad.visible + bad.hidden == n - 1);

  // The object's files removed: the rest verifies.
  remove_pvs_object(dir, 1);
  CHECK(check::check_pvs_dir(dir).verified);

  // No object at all, no scene: malformed.
  for (int k = 0; k < n; ++k) remove_pvs_object(dir, k);
  CHECK(check::check_pvs_dir(dir).malformed);
  ::rmdir((dir + "/objects").c_str());
  ::unlink((dir + "/scene.off").c_str());
  CHECK(check::check_pvs_dir(dir).malformed);
  ::rmdir(dir.c_str());
}
