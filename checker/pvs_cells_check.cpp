#include "checker/pvs_cells_check.hpp"

#include "checker/cell_file.hpp"
#include "checker/lines.hpp"
#include "checker/visible_check.hpp"
#include "exact/core/query_scenes.hpp"
#include "exact/core/source.hpp"

#include <algorithm>
#include <array>
#include <dirent.h>
#include <fstream>
#include <map>
#include <optional>

namespace psp::check {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kFaces = 6;
const char* const kFaceName[kFaces] = {"-x", "+x", "-y", "+y", "-z", "+z"};  // view_cell_faces' order

// A cell's or object's index: digits, no leading zero (so one index has one name).
bool index_name(const std::string& s) {
  return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
         (s.size() == 1 || s[0] != '0');
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The entries of a directory but ".", ".." and writers' temporaries; nullopt
// when it cannot be opened.
std::optional<std::vector<std::string>> entries(const std::string& path) {
  DIR* d = ::opendir(path.c_str());
  if (!d) return std::nullopt;
  std::vector<std::string> out;
  for (dirent* e; (e = ::readdir(d));) {
    const std::string n = e->d_name;
    if (n == "." || n == ".." || n.find(".tmp.") != std::string::npos) continue;
    out.push_back(n);
  }
  ::closedir(d);
  return out;
}

// "K.face-F.pspquery" (kind 1) or "K.face-F.pspvcert" (kind 2).
bool face_file(const std::string& n, long& k, int& f, int& kind) {
  const bool query = ends_with(n, ".pspquery"), cert = ends_with(n, ".pspvcert");
  if (!query && !cert) return false;
  const std::string stem = n.substr(0, n.size() - 9);
  const auto dot = stem.find(".face-");
  if (dot == std::string::npos || dot + 7 != stem.size()) return false;
  const std::string ks = stem.substr(0, dot);
  const char fc = stem.back();
  if (!index_name(ks) || fc < '0' || fc >= '0' + kFaces) return false;
  k = std::stol(ks);
  f = fc - '0';
  kind = query ? 1 : 2;
  return true;
}

std::string without_verdict(const std::string& message) {
  const std::string head = "REJECTED: ";
  return message.rfind(head, 0) == 0 ? message.substr(head.size()) : message;
}

}  // namespace

void check_pvs_cells(const Scene& scene, const std::string& base, PvsVerdict& v, double time_limit,
                     Clock::time_point start) {
  const std::string cells_dir = base + kPvsCells;
  const auto names = entries(cells_dir);
  if (!names) {
    v.malformed = true;
    v.message = "REJECTED: " + cells_dir + "/: cannot open the directory of the cells";
    return;
  }
  auto reject = [&](const std::string& file, const std::string& why) { v.rejected.push_back({file, "REJECTED: " + why}); };
  std::vector<long> cells;
  for (const std::string& n : *names) {
    if (index_name(n)) cells.push_back(std::stol(n));
    else reject(std::string(kPvsCells) + "/" + n, std::string(kPvsCells) + "/" + n + ": not a cell's directory (cells/C, C = 0, 1, ...)");
  }
  std::sort(cells.begin(), cells.end());
  if (cells.empty() && v.rejected.empty()) {
    v.malformed = true;
    v.message = "REJECTED: " + cells_dir + "/: no cell (cells/C/cell.pspcell)";
    return;
  }
  std::map<long, std::pair<std::vector<int>, long>> targets;  // object -> (target, the first cell with it)
  long answers = 0;
  for (const long c : cells) {
    PvsVerdict::Cell tally;
    tally.cell = c;
    const std::string rel = std::string(kPvsCells) + "/" + std::to_string(c) + "/";
    const std::string cell_name = rel + "cell.pspcell";
    std::optional<CellCorners> corners;
    {
      std::ifstream in(base + cell_name, std::ios::binary);
      if (!in) {
        reject(cell_name, cell_name + ": cannot open the cell's corners (cell " + std::to_string(c) +
                              "'s objects are not checked)");
      } else {
        try {
          corners = read_cell_file(in, cell_name);
        } catch (const Reject& r) {
          reject(cell_name, r.what + " (cell " + std::to_string(c) + "'s objects are not checked)");
        }
      }
    }
    if (!corners) {
      ++tally.rejected;
      v.cells.push_back(tally);
      continue;
    }
    // The six sources, derived here from the corners alone.
    std::vector<Source> faces;
    for (const auto& f : view_cell_faces(ViewCell{corners->lo, corners->hi})) faces.push_back(make_source(f));
    const auto files = entries(base + rel + "objects");
    if (!files) {
      reject(rel + "objects/", rel + "objects/: cannot open the directory of the cell's objects");
      ++tally.rejected;
      v.cells.push_back(tally);
      continue;
    }
    std::map<long, std::array<int, kFaces>> have;  // object -> per face: 1 query, 2 certificate, 3 both
    for (const std::string& n : *files) {
      long k = 0;
      int f = 0, kind = 0;
      if (face_file(n, k, f, kind)) {
        have[k][static_cast<size_t>(f)] |= kind;  // value-initialized: zeros
      } else if (ends_with(n, ".pspquery") || ends_with(n, ".pspvcert")) {
        reject(rel + "objects/" + n, rel + "objects/" + n + ": not K.face-F.pspquery or .pspvcert (F = 0..5)");
        ++tally.rejected;
      }
    }
    for (const auto& [k, bits] : have) {
      const std::string who = "cell " + std::to_string(c) + ", object " + std::to_string(k);
      const std::string stem = rel + "objects/" + std::to_string(k) + ".face-";
      auto qname = [&](int f) { return stem + std::to_string(f) + ".pspquery"; };
      auto cname = [&](int f) { return stem + std::to_string(f) + ".pspvcert"; };
      auto at_face = [&](int f) { return who + ", face " + std::to_string(f) + " (" + kFaceName[f] + "): "; };
      auto refuse = [&](int f, const std::string& why) {
        reject(f >= 0 ? qname(f) : stem + "*", (f >= 0 ? at_face(f) : who + ": ") + why);
        ++tally.rejected;
      };
      // The files there, before any proof is read.
      int present = 0, missing = -1, broken = -1;
      for (int f = 0; f < kFaces; ++f) {
        if (bits[static_cast<size_t>(f)]) ++present;
        else if (missing < 0) missing = f;
        if (bits[static_cast<size_t>(f)] && bits[static_cast<size_t>(f)] != 3 && broken < 0) broken = f;
      }
      if (broken >= 0) {
        refuse(broken, bits[static_cast<size_t>(broken)] == 1 ? cname(broken) + ": the query without its certificate"
                                                             : cname(broken) + ": a certificate without its query " +
                                                                   qname(broken));
        continue;
      }
      if (present != 1 && present != kFaces) {
        refuse(missing, "no files: a HIDDEN answer needs the proofs of all six faces, a VISIBLE one the witness of one (" +
                            std::to_string(present) + " faces have files)");
        continue;
      }
      bool ok = true, visible = false;
      std::vector<int> target;
      int target_face = -1;
      for (int f = 0; f < kFaces && ok; ++f) {
        if (!bits[static_cast<size_t>(f)]) continue;
        std::ifstream qf(base + qname(f), std::ios::binary), cf(base + cname(f), std::ios::binary);
        if (!qf || !cf) {
          refuse(f, (!qf ? qname(f) : cname(f)) + ": cannot open it");
          ok = false;
          break;
        }
        VisibleQuery read;
        const Verdict one = check_visible(scene, qf, base + qname(f), cf, base + cname(f),
                                          seconds_left(time_limit, start), &read);
        v.work += one.work;
        v.certificate_bytes += one.certificate_bytes;
        if (one.limit_exceeded || one.internal_error) {
          stopped_at(v, one, time_limit, qname(f), "answers");
          return;
        }
        if (!one.verified) {
          refuse(f, without_verdict(one.message));
          ok = false;
        } else if (!same_corners(read.source, faces[static_cast<size_t>(f)])) {
          refuse(f, "the query's source " + to_string(read.source) + " is not the cell's face " + std::to_string(f) +
                        " (" + kFaceName[f] + ": " + to_string(faces[static_cast<size_t>(f)]) + ", from " + cell_name +
                        ")");
          ok = false;
        } else if (target_face >= 0 && read.target != target) {
          refuse(f, "its target is not face " + std::to_string(target_face) + "'s (one object, one target)");
          ok = false;
        } else {
          if (target_face < 0) target = read.target, target_face = f;
          visible = read.visible;
          if (present == kFaces && read.visible) {
            refuse(f, "VISIBLE among the files of six faces: a VISIBLE answer is one face's witness, a HIDDEN one "
                      "six proofs");
            ok = false;
          } else if (present == 1 && !read.visible) {
            refuse(missing, "no files: HIDDEN from face " + std::to_string(f) +
                                " alone; a HIDDEN answer needs the proofs of all six faces");
            ok = false;
          }
        }
      }
      if (!ok) continue;
      const auto [it, first] = targets.try_emplace(k, target, c);
      if (!first && it->second.first != target) {
        refuse(target_face, "its target is not object " + std::to_string(k) + "'s in cell " +
                                std::to_string(it->second.second) + " (one object, one target)");
        continue;
      }
      ++answers;
      (visible ? tally.visible : tally.hidden) += 1;
      (visible ? v.visible : v.hidden) += 1;
    }
    v.cells.push_back(tally);
  }
  if (answers == 0 && v.rejected.empty()) {
    v.malformed = true;
    v.message = "REJECTED: " + cells_dir + "/: no object's files (cells/C/objects/K.face-F.pspquery)";
  }
}

}  // namespace psp::check
