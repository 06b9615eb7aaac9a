// A certified PVS of view cells (psp pvs --cells ... --certify DIR;
// docs/visible-certificate-format.md, "View cells"): a walled cell that
// sees out only through a hole verifies with VISIBLE and HIDDEN objects;
// check_pvs_dir rejects, naming cell, object and face, a HIDDEN object with
// a face's files missing, a face proved from another source (a shifted
// square, a face of another cell), a face proving another target, and
// every edit of cell.pspcell (moved, malformed, empty, huge); two cells in
// two shards into one DIR verify together.
#include "support.hpp"

#include "checker/pvs_check.hpp"
#include "exact/core/query_scenes.hpp"
#include "exact/core/source.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/pvs_cell_files.hpp"
#include "exact/query/visible_files.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

using namespace psp;

namespace {

std::string temporary_directory() { return test::temporary_directory("psp-pvs-cells"); }
using test::file_text;

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

bool exists(const std::string& path) { return static_cast<bool>(std::ifstream(path)); }

using test::walled_box;

// Certifies the shard's objects of every cell into dir as `psp pvs --cells
// --certify` does; the number of files written.
long certify_cells(const std::string& dir, const Scene& scene, const std::vector<ViewCell>& cells, int shard,
                   int shards, int jobs) {
  PvsOptions o;
  o.visible.certify = true;
  o.shard = shard, o.shards = shards, o.jobs = jobs;
  write_pvs_scene(dir, visible_certificate_scene(scene));
  std::mutex lock;
  long written = 0;
  size_t c = 0;
  long wrong = 0;
  o.answered = [&](PvsEntry& e) {  // on several threads: no Catch assertions here
    if (e.answer.uncertified != 0) throw std::logic_error("a fact not certified");
    const auto files = pvs_cell_object_files(cells[c], e);
    if (files.size() != (e.answer.visible ? 1u : 6u)) {
      std::lock_guard<std::mutex> g(lock);
      ++wrong;
    }
    write_pvs_cell_object(dir, static_cast<int>(c), e.object, files);
    std::string().swap(e.answer.certificate);
    std::vector<VisibleAnswer>().swap(e.face_answers);
    std::lock_guard<std::mutex> g(lock);
    written += static_cast<long>(files.size());
  };
  for (c = 0; c < cells.size(); ++c) {
    write_pvs_cell(dir, static_cast<int>(c), cells[c]);
    const PvsResult r = pvs(scene, cells[c], scene_objects(scene), o);
    for (const auto& e : r.entries) CHECK(e.face_answers.empty());
  }
  CHECK(wrong == 0);
  return written;
}

// The honest query and certificate of `target` from `source` (certified).
VisibleCertificateFiles honest(const Scene& scene, const Source& source, const std::vector<int>& target,
                               bool visible) {
  VisibleOptions vo;
  vo.certify = true;
  const VisibleAnswer a = visible_from(scene, source, target, vo);
  REQUIRE(a.visible == visible);
  REQUIRE(a.uncertified == 0);
  return visible_query_files(source, target, a);
}

void put(const std::string& dir, int cell, int object, int face, const VisibleCertificateFiles& f) {
  write_text(pvs_cell_query_path(dir, cell, object, face), f.query);
  write_text(pvs_cell_certificate_path(dir, cell, object, face), f.certificate);
}

// The one rejection of a check, whose message must contain `names`.
void rejected_once(const std::string& dir, const std::string& names, const std::string& file = "") {
  const check::PvsVerdict v = check::check_pvs_dir(dir);
  INFO(v.message);
  CHECK_FALSE(v.verified);
  CHECK_FALSE(v.malformed);
  REQUIRE(v.rejected.size() == 1);
  INFO(v.rejected[0].message);
  CHECK(v.rejected[0].message.find(names) != std::string::npos);
  if (!file.empty()) CHECK(v.rejected[0].file == file);
}

}  // namespace

TEST_CASE("pvs cells certificate: a walled cell verifies; a missing, shifted or foreign face is named",
          "[pvs][visible-cert]") {
  const Scene s = walled_box();
  const ViewCell cell{{1, 1, 1}, {3, 3, 3}};
  const std::string dir = temporary_directory();
  // Ten objects VISIBLE (one face's files each), object 10 HIDDEN (six).
  CHECK(certify_cells(dir, s, {cell}, 0, 1, 2) == 10 + 6);
  CHECK(file_text(dir + "/cells/0/cell.pspcell") == pvs_cell_text(cell));
  CHECK(exists(pvs_cell_query_path(dir, 0, 9, 5)));  // seen through the hole, from +z
  for (int f = 0; f < 5; ++f) CHECK_FALSE(exists(pvs_cell_query_path(dir, 0, 9, f)));
  // Each face's files are psp visible's from that face.
  const auto faces = view_cell_faces(cell);
  for (int f = 0; f < 6; ++f) {
    const VisibleCertificateFiles one = honest(s, make_source(faces[static_cast<size_t>(f)]), {10}, false);
    CHECK(file_text(pvs_cell_query_path(dir, 0, 10, f)) == one.query);
    CHECK(file_text(pvs_cell_certificate_path(dir, 0, 10, f)) == one.certificate);
  }

  const check::PvsVerdict v = check::check_pvs_dir(dir);
  INFO(v.message);
  REQUIRE(v.verified);
  CHECK(v.visible == 10);
  CHECK(v.hidden == 1);
  REQUIRE(v.cells.size() == 1);
  CHECK(v.cells[0].cell == 0);
  CHECK(v.cells[0].visible == 10);
  CHECK(v.cells[0].hidden == 1);
  CHECK(v.message == "VERIFIED: 11 answers of 1 cells (10 VISIBLE, 1 HIDDEN, 0 rejected)");

  const std::string q3 = file_text(pvs_cell_query_path(dir, 0, 10, 3)),
                    c3 = file_text(pvs_cell_certificate_path(dir, 0, 10, 3));
  SECTION("a HIDDEN object without one face's files") {
    ::unlink(pvs_cell_query_path(dir, 0, 10, 3).c_str());
    ::unlink(pvs_cell_certificate_path(dir, 0, 10, 3).c_str());
    rejected_once(dir, "cell 0, object 10, face 3 (+y): no files", "cells/0/objects/10.face-3.pspquery");
    CHECK(check::check_pvs_dir(dir).visible == 10);
  }
  SECTION("a face's certificate alone") {
    ::unlink(pvs_cell_query_path(dir, 0, 10, 3).c_str());
    rejected_once(dir, "cell 0, object 10, face 3 (+y): cells/0/objects/10.face-3.pspvcert: a certificate without");
  }
  SECTION("a face proved from a shifted square") {
    // An honest HIDDEN proof, but from the -y face moved by 1/2 along x.
    std::vector<Point3> shifted = faces[2];
    for (auto& p : shifted) p.x += Rat(1, 2);
    put(dir, 0, 10, 2, honest(s, make_source(shifted), {10}, false));
    rejected_once(dir, "cell 0, object 10, face 2 (-y): the query's source 3/2,1,1;");
  }
  SECTION("a face proving another target") {
    // Object 9 is HIDDEN from the -z face too: a true proof of the wrong target.
    put(dir, 0, 10, 4, honest(s, make_source(faces[4]), {9}, false));
    rejected_once(dir, "cell 0, object 10, face 4 (-z): its target is not face 0's");
  }
  SECTION("a HIDDEN face's files beside a VISIBLE one's") {
    put(dir, 0, 9, 0, honest(s, make_source(faces[0]), {9}, false));
    rejected_once(dir, "cell 0, object 9, face 1 (+x): no files");
  }
  SECTION("one HIDDEN face alone") {
    for (int f = 1; f < 6; ++f) {
      ::unlink(pvs_cell_query_path(dir, 0, 10, f).c_str());
      ::unlink(pvs_cell_certificate_path(dir, 0, 10, f).c_str());
    }
    rejected_once(dir, "cell 0, object 10, face 1 (+x): no files: HIDDEN from face 0 alone");
  }
  SECTION("a face file of another name") {
    write_text(dir + "/cells/0/objects/010.face-3.pspquery", q3);
    write_text(dir + "/cells/0/objects/010.face-3.pspvcert", c3);
    const check::PvsVerdict bad = check::check_pvs_dir(dir);
    CHECK_FALSE(bad.verified);
    CHECK(bad.rejected.size() == 2);
    CHECK(bad.rejected[0].message.find("not K.face-F.pspquery") != std::string::npos);
  }
  SECTION("cell.pspcell edited") {
    const std::string path = dir + "/cells/0/cell.pspcell";
    // Moved: no face of any object is the cell's any more.
    write_text(path, "PSPCELL 1.0\nlo 1/2 1/2 1/2\nhi 3 3 3\nend\n");
    const check::PvsVerdict moved = check::check_pvs_dir(dir);
    CHECK_FALSE(moved.verified);
    CHECK(moved.rejected.size() == 11);
    CHECK(moved.rejected[0].message.find("cell 0, object 0, face") != std::string::npos);
    CHECK(moved.rejected[0].message.find("is not the cell's face") != std::string::npos);
    // Broken: the cell is rejected, its objects not checked.
    const std::string huge(20000, '7');
    const char nul[] = "PSPCELL 1.0\nlo 1 1 1\0\nhi 3 3 3\nend\n";
    std::string long_file = "PSPCELL 1.0\n";
    while (long_file.size() < 70000) long_file += "# padding padding padding padding padding padding\n";
    long_file += "lo 1 1 1\nhi 3 3 3\nend\n";
    const std::pair<std::string, std::string> edits[] = {
        {"PSPCELL 1.0\nlo 1 1\nhi 3 3 3\nend\n", "cell.pspcell:2: 'lo' needs 3 values"},
        {"PSPCELL 1.0\nlo 1 1 3\nhi 3 3 3\nend\n", "cell.pspcell:3: the cell is empty: lo's z"},
        {"PSPCELL 1.0\nlo 1 1 1\nhi 3 0 3\nend\n", "the cell is empty: lo's y"},
        {"PSPCELL 1.0\nlo 1 1 1\nhi 3 3 1/0\nend\n", "cell.pspcell:3:"},
        {"PSPCELL 1.0\nlo 1 1 1\nhi 3 3 " + huge + "\nend\n", "more than 10000 characters"},
        {"PSPCELL 1.0\nlo 1 1 1e999999999\nhi 3 3 3\nend\n", "exponent"},
        {long_file, "longer than 65536 bytes"},
        {"PSPCELL 2.0\nlo 1 1 1\nhi 3 3 3\nend\n", "unsupported PSPCELL version"},
        {"PSPCELL 1.0\nlo 1 1 1\nhi 3 3 3\n", "expected 'end'"},
        {"PSPCELL 1.0\nlo 1 1 1\nhi 3 3 3\nend\nlo 0 0 0\n", "after 'end'"},
        {std::string(nul, sizeof nul - 1), "NUL"},
        {"", "empty"},
    };
    for (const auto& [text, reason] : edits) {
      CAPTURE(reason);
      write_text(path, text);
      rejected_once(dir, reason, "cells/0/cell.pspcell");
      CHECK(check::check_pvs_dir(dir).visible + check::check_pvs_dir(dir).hidden == 0);
    }
    ::unlink(path.c_str());
    rejected_once(dir, "cells/0/cell.pspcell: cannot open", "cells/0/cell.pspcell");
  }
  SECTION("a DIR with both objects/ and cells/, or with no cell") {
    ::mkdir((dir + "/objects").c_str(), 0777);
    CHECK(check::check_pvs_dir(dir).malformed);
  }
}

TEST_CASE("pvs cells certificate: two cells in two shards verify together; a witness of another cell is refused",
          "[pvs][visible-cert]") {
  const Scene s = walled_box();
  const std::vector<ViewCell> cells = {{{1, 1, 1}, {2, 3, 3}}, {{2, 1, 1}, {3, 3, 3}}};
  const std::string dir = temporary_directory();
  certify_cells(dir, s, cells, 0, 2, 1);
  certify_cells(dir, s, cells, 1, 2, 2);
  const check::PvsVerdict v = check::check_pvs_dir(dir);
  INFO(v.message);
  REQUIRE(v.verified);
  REQUIRE(v.cells.size() == 2);
  for (const auto& c : v.cells) {
    CHECK(c.visible + c.hidden == 11);
    CHECK(c.hidden >= 1);  // object 10 at least
    CHECK(c.rejected == 0);
  }
  CHECK(v.visible + v.hidden == 22);

  // Another grid into the DIR: refused, the cell kept.
  CHECK_THROWS_AS(write_pvs_cell(dir, 1, ViewCell{{2, 1, 1}, {3, 3, 4}}), std::invalid_argument);
  CHECK(file_text(dir + "/cells/1/cell.pspcell") == pvs_cell_text(cells[1]));

  // Object 9 (above the hole) is VISIBLE from both cells; cell 1's witness
  // put in cell 0 (as the same face) is a true witness from the wrong source.
  int f = 0;
  while (f < 6 && !exists(pvs_cell_query_path(dir, 1, 9, f))) ++f;
  REQUIRE(f < 6);
  remove_pvs_cell_object(dir, 0, 9);
  write_text(pvs_cell_query_path(dir, 0, 9, f), file_text(pvs_cell_query_path(dir, 1, 9, f)));
  write_text(pvs_cell_certificate_path(dir, 0, 9, f), file_text(pvs_cell_certificate_path(dir, 1, 9, f)));
  rejected_once(dir, "cell 0, object 9, face " + std::to_string(f) + " (", 
                "cells/0/objects/9.face-" + std::to_string(f) + ".pspquery");
  rejected_once(dir, "is not the cell's face " + std::to_string(f));
  const check::PvsVerdict bad = check::check_pvs_dir(dir);
  REQUIRE(bad.cells.size() == 2);
  CHECK(bad.cells[0].rejected == 1);
  CHECK(bad.cells[1].rejected == 0);

  // The object's files removed: the rest verifies.
  remove_pvs_cell_object(dir, 0, 9);
  CHECK(check::check_pvs_dir(dir).verified);
  std::system(("rm -rf '" + dir + "'").c_str());
}
