// psp pvs SCENE [--source POLY | --source-face K | --cells LO;HI[;NX,NY,NZ]]
//   [--objects faces|groups|components|ranges:...] [--json | --csv] [--shard i/N] [--jobs J]
//   [--certify DIR]:
// every object's answer from the source (SPEC §8's PVS), or from each view
// cell of a grid, with its witness; --certify DIR writes each object's proof
// for `psp check --pvs DIR` (with --cells: per cell, the proof of each face
// an answer needs; exact/query/pvs_cell_files.hpp).
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/json.hpp"
#include "cli/limits.hpp"
#include "cli/progress.hpp"
#include "cli/query_options.hpp"
#include "cli/scene_source.hpp"
#include "cli/shards.hpp"
#include "cli/visible_json.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/cpus.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/query_hints.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/pvs_certify.hpp"
#include "exact/query/visible_files.hpp"
#include "exact/core/version.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <optional>
#include <unistd.h>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace psp::cli {

namespace {

// "x,y,z;x,y,z[;NX,NY,NZ]": the box from lo to hi, cut into NX x NY x NZ cells.
std::vector<ViewCell> parse_cells(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string p; std::getline(in, p, ';');) parts.push_back(p);
  if (parts.size() != 2 && parts.size() != 3)
    throw UsageError("psp pvs: --cells '" + text + "': want x0,y0,z0;x1,y1,z1[;NX,NY,NZ]");
  auto point = [&](const std::string& s) {
    std::vector<std::string> c;
    std::stringstream ps(s);
    for (std::string x; std::getline(ps, x, ',');) c.push_back(x);
    if (c.size() != 3) throw UsageError("psp pvs: --cells corner '" + s + "' must be x,y,z");
    Rat v[3];
    for (int a = 0; a < 3; ++a) {
      auto r = parse_rational(c[static_cast<size_t>(a)]);
      if (!r.ok) throw UsageError("psp pvs: --cells corner '" + s + "': " + r.error);
      v[a] = r.value;
    }
    return Point3{v[0], v[1], v[2]};
  };
  const Point3 lo = point(parts[0]), hi = point(parts[1]);
  if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z))
    throw UsageError("psp pvs: --cells: the first corner must be below the second on every axis");
  long n[3] = {1, 1, 1};
  if (parts.size() == 3) {
    std::stringstream ns(parts[2]);
    char c1 = 0, c2 = 0;
    if (!(ns >> n[0] >> c1 >> n[1] >> c2 >> n[2]) || c1 != ',' || c2 != ',' || !ns.eof() || n[0] < 1 || n[1] < 1 ||
        n[2] < 1 || n[0] * n[1] * n[2] > 4096)
      throw UsageError("psp pvs: --cells grid '" + parts[2] + "': want NX,NY,NZ >= 1, at most 4096 cells");
  }
  std::vector<ViewCell> cells;
  for (long k = 0; k < n[2]; ++k)
    for (long j = 0; j < n[1]; ++j)
      for (long i = 0; i < n[0]; ++i) {
        auto at = [](const Rat& a, const Rat& b, long t, long count) -> Rat { return a + (b - a) * Rat(t) / Rat(count); };
        cells.push_back({{at(lo.x, hi.x, i, n[0]), at(lo.y, hi.y, j, n[1]), at(lo.z, hi.z, k, n[2])},
                         {at(lo.x, hi.x, i + 1, n[0]), at(lo.y, hi.y, j + 1, n[1]), at(lo.z, hi.z, k + 1, n[2])}});
      }
  return cells;
}

std::string point_text(const Point3& p) { return to_string(p.x) + "," + to_string(p.y) + "," + to_string(p.z); }

const char* const kCsvHeader = "cell,object,name,answer,face,source_face,p,q,cells,seconds";

class Writer {
 public:
  Writer(const Args& args, const Scene& scene, std::ostream& out)
      : json_(args.has("json")), csv_(args.has("csv")), scene_(scene), out_(out) {
    if (csv_) out_ << kCsvHeader << '\n';
  }
  void entry(int cell, const PvsEntry& e) {
    const VisibleAnswer& a = e.answer;
    const std::string name = object_name(scene_, static_cast<size_t>(e.object));
    if (json_) {
      JsonObject j = json_document("pvs");
      if (cell >= 0) j.add("cell", cell);
      j.add("object", e.object).add("name", name).raw("faces", int_list(e.faces));
      add_answer(j, a);
      if (cell >= 0) j.add("source_face", e.source_face);
      j.add("cells", a.stats.cells).add("seconds", a.stats.seconds);
      out_ << j.str() << '\n';
    } else if (csv_) {
      out_ << cell << ',' << e.object << ",\"" << name << "\"," << (a.visible ? "VISIBLE" : "HIDDEN") << ','
                << a.witness_face << ',' << e.source_face << ','
                << (a.witness ? "\"" + point_text(a.witness->first) + "\"" : "") << ','
                << (a.witness ? "\"" + point_text(a.witness->second) + "\"" : "") << ',' << a.stats.cells << ','
                << a.stats.seconds << '\n';
    } else {
      if (cell >= 0) out_ << "cell " << cell << ": ";
      out_ << name << ": " << (a.visible ? "VISIBLE" : "HIDDEN");
      if (a.witness)
        out_ << " (face " << a.witness_face << ", witness " << a.witness->first << " -> " << a.witness->second
                  << ")";
      out_ << '\n';
    }
  }

 private:
  bool json_, csv_;
  const Scene& scene_;
  std::ostream& out_;
};

// --out DIR: everything that changes an answer line, for the shard's
// manifest (cli/shards.hpp): the scene's text (hashed), the format, the
// counts, and every option but those that only schedule the work (--certify
// DIR counts: a rerun with it must not skip a shard answered without).
std::string pvs_identity(const Args& args, const Scene& scene, size_t objects, size_t cells) {
  static const std::set<std::string> scheduling = {"shard", "jobs", "out", "quiet", "time-limit", "max-memory",
                                                   "help", "merge"};
  std::string text = std::string("version ") + kVersion + "\nscene " + fnv1a_hex(visible_certificate_scene(scene)) +
                     "\nformat " + (args.has("csv") ? "csv" : "jsonl") + "\nobjects_count " +
                     std::to_string(objects) + "\ncells_count " + std::to_string(cells) + "\n";
  for (const auto& [k, v] : args.values())
    if (!scheduling.count(k)) text += "option-" + k + " " + v + "\n";
  return text;
}

long identity_long(const ShardManifest& m, const std::string& key) {
  auto it = m.identity.find(key);
  try {
    if (it != m.identity.end()) return std::stol(it->second);
  } catch (const std::exception&) {
  }
  throw UsageError("psp pvs --merge: " + m.path + " has no valid '" + key + "' line");
}

// (cell, object) of an answer line: the first two CSV fields, or the JSON
// keys "cell" (absent without --cells: -1) and "object".
std::pair<long, long> line_key(const std::string& line, bool csv) {
  if (csv) {
    const size_t c = line.find(',');
    return {std::stol(line.substr(0, c)), std::stol(line.substr(c + 1))};
  }
  auto number = [&](const char* key) -> long {
    const size_t at = line.find(key);
    return at == std::string::npos ? -1 : std::stol(line.substr(at + std::strlen(key)));
  };
  return {number("\"cell\": "), number("\"object\": ")};
}

// psp pvs --merge [DIR...] --out DIR: one complete set of shards into
// DIR/pvs.csv or DIR/pvs.jsonl, the lines in the order of one run.
int merge_pvs(const Args& args) {
  const std::string out = args.get("out");
  if (out.empty()) throw UsageError("psp pvs --merge: give --out DIR (where pvs.csv or pvs.jsonl goes)");
  std::vector<std::string> dirs{out};
  for (const auto& d : args.positional())
    if (d != out) dirs.push_back(d);
  const auto set = complete_set(find_manifests(dirs, "pvs", "pvs"), "pvs",
                                "each shard run with --out DIR writes DIR/pvs.shard-i-of-N.done when all its answers "
                                "are written; rerun the missing ones");
  const bool csv = set.front().identity.at("format") == "csv";
  std::vector<std::pair<std::pair<long, long>, std::string>> lines;
  long total = 0;
  for (const auto& m : set) {
    const std::string path = m.dir + "/" + m.data;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError("psp pvs --merge: " + path + " (named by " + m.path + ") is missing");
    long count = 0;
    std::string line;
    if (csv && (!std::getline(in, line) || line != kCsvHeader))
      throw UsageError("psp pvs --merge: " + path + ":1: not the CSV header of this version");
    while (std::getline(in, line)) {
      try {
        lines.emplace_back(line_key(line, csv), line);
      } catch (const std::exception&) {
        throw UsageError("psp pvs --merge: " + path + ":" + std::to_string(count + 1 + csv) + ": not an answer line");
      }
      ++count;
    }
    if (count != m.entries)
      throw UsageError("psp pvs --merge: " + path + " has " + std::to_string(count) + " answers, its manifest " +
                       m.path + " says " + std::to_string(m.entries) + "; rerun that shard");
    total += count;
  }
  const long want = identity_long(set.front(), "objects_count") * identity_long(set.front(), "cells_count");
  if (total != want)
    throw UsageError("psp pvs --merge: the shards hold " + std::to_string(total) + " answers, the PVS has " +
                     std::to_string(want));
  std::stable_sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string text = csv ? std::string(kCsvHeader) + "\n" : std::string();
  for (const auto& [key, line] : lines) text += line + "\n";
  const std::string file = out + "/pvs." + (csv ? "csv" : "jsonl");
  write_file_atomically(file, text);
  if (!args.has("quiet"))
    std::cerr << "psp pvs: merged " << set.size() << " shard(s), " << total << " answers into " << file << "\n";
  return kExitOk;
}

}  // namespace

int cmd_pvs(int argc, char** argv) {
  std::vector<OptionSpec> specs = scene_options();
  const auto src = source_options();
  specs.insert(specs.end(), src.begin(), src.end());
  specs.insert(specs.end(), {
      {"cells", true, "x0,y0,z0;x1,y1,z1[;NX,NY,NZ]: the PVS of each view cell of this box's grid instead"},
      {"json", false, "one JSON line per object (per cell and object with --cells)"},
      {"csv", false, "CSV with a header line"},
      {"shard", true, "i/N: answer every N-th object, from the i-th (for batch schedulers)"},
      {"jobs", true, "J threads (default: the CPUs this process may use)"},
      {"out", true, "DIR: write the answers (--json or --csv) to DIR/pvs[.shard-i-of-N].jsonl|csv at once, then its manifest .done; a complete shard is not redone"},
      {"merge", false, "join one complete set of shards (--out DIR and the DIRs given) into DIR/pvs.csv|jsonl"},
      {"certify", true,
       "DIR: write DIR/scene.off and each object's proof DIR/objects/K.pspquery, K.pspvcert (psp check --pvs DIR);\n"
       "with --cells DIR/cells/C/cell.pspcell and DIR/cells/C/objects/K.face-F.pspquery, .pspvcert"},
      {"quiet", false, "no progress on stderr"},
  });
  const auto skips = skip_options(), limits = query_limit_options();
  specs.insert(specs.end(), skips.begin(), skips.end());
  specs.insert(specs.end(), limits.begin(), limits.end());
  specs.push_back({"help", false, "this help"});
  Args args("pvs", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp pvs SCENE [--source POLY | --source-face K | --cells LO;HI[;NX,NY,NZ]] [--objects BY]\n"
                 "                 [--json | --csv] [--shard i/N] [--jobs J]   (-: stdin)\n"
                 "Every object of the scene (faces by default) VISIBLE, with a witness, or HIDDEN from the\n"
                 "source (SPEC §8: the potentially visible set); with --cells, from each view cell of the\n"
                 "grid (an object is VISIBLE from a cell iff from one of its six faces, each facing out).\n"
                 "A summary goes to stderr. Exit 0 whatever the answers.\n"
                 "--certify DIR writes DIR/scene.off once and, per answered object K,\n"
                 "DIR/objects/K.pspquery and K.pspvcert (docs/visible-certificate-format.md), each atomically,\n"
                 "as it is answered; shards may share one DIR. With --cells: per cell C DIR/cells/C/cell.pspcell\n"
                 "(its corners) and, per object, the files K.face-F.pspquery, .pspvcert of the face F (0..5:\n"
                 "-x,+x,-y,+y,-z,+z) that sees it, or of all six faces when it is HIDDEN. An object whose\n"
                 "proof has a fact that could not be made gets no files (exit 1, naming it).\n"
                 "--out DIR (with --json or --csv) writes the answers to DIR/pvs.shard-i-of-N.csv|jsonl (pvs.csv\n"
                 "unsharded) at once when all are answered, then DIR/pvs.shard-i-of-N.done; a rerun of a complete\n"
                 "shard does nothing. psp pvs --merge [DIR...] --out DIR exits 2 unless every shard 1..N of one\n"
                 "set (same scene, options, version) is there, naming the missing, and writes DIR/pvs.csv|jsonl.\n"
              << Args::usage(specs) << kExitCodesHelp;
    return kExitOk;
  }
  if (args.has("merge")) return merge_pvs(args);
  if (args.has("json") && args.has("csv")) throw UsageError("psp pvs: give --json or --csv, not both");
  const std::string out_dir = args.get("out");
  if (args.has("out") && !args.has("json") && !args.has("csv"))
    throw UsageError("psp pvs: --out DIR writes --json or --csv answers: give one");
  Watchdog watchdog;
  arm_query_limits(args, watchdog);
  Scene scene = load_query_scene(args);
  PvsOptions o;
  o.visible = visible_options_of(args);
  o.jobs = static_cast<int>(args.get_int("jobs", std::min(available_cpus(), 256), 1, 256));
  if (args.has("shard")) {
    const auto [i, n] = parse_shard("pvs", args.get("shard"));
    o.shard = i - 1;
    o.shards = n;
  }
  std::vector<ViewCell> cells;
  std::optional<Source> source;
  if (args.has("cells")) {
    if (args.has("source") || args.has("source-face") || args.has("window"))
      throw UsageError("psp pvs: give --cells or a source, not both");
    cells = parse_cells(args.get("cells"));
  } else {
    source = choose_source(args, scene);
  }
  const auto objects = scene_objects(scene);
  // --out DIR: this shard's files, and a complete earlier run of it.
  const std::string stem = shard_stem("pvs", o.shard + 1, o.shards);
  const std::string data_name = stem + (args.has("csv") ? ".csv" : ".jsonl");
  const std::string identity = pvs_identity(args, scene, objects.size(), source ? 1 : cells.size());
  if (!out_dir.empty()) {
    make_directories(out_dir);
    ShardManifest done;
    if (read_manifest(out_dir + "/" + stem + ".done", "pvs", done) && done.shard == o.shard + 1 &&
        done.shards == o.shards && done.data == data_name) {
      std::ifstream probe(out_dir + "/" + data_name);
      if (probe && first_difference(done.identity, identity_map(identity)).empty()) {
        if (!args.has("quiet"))
          std::cerr << "psp pvs: " << out_dir << "/" << data_name << " is complete (" << done.entries
                    << " answers, " << stem << ".done); nothing to do\n";
        return kExitOk;
      }
    }
  }
  // --certify: each proof is written as soon as it is answered, and dropped.
  const std::string cert_dir = args.get("certify");
  std::optional<PvsCertifier> certifier;
  if (!cert_dir.empty()) {
    o.visible.certify = true;
    certifier.emplace(cert_dir, scene);
    if (source) o.answered = certifier->for_source(*source);
  }
  std::ostringstream buffer;  // --out: written at once when complete
  Writer out(args, scene, out_dir.empty() ? std::cout : buffer);
  long entries = 0;
  Progress progress("pvs", !args.has("quiet"));
  const size_t runs = source ? 1 : cells.size();
  const auto geometry = std::make_shared<const SceneGeometry>(scene);  // shared by every cell
  long visible = 0, hidden = 0;
  double seconds = 0;
  for (size_t c = 0; c < runs; ++c) {
    if (certifier && !source) o.answered = certifier->for_cell(static_cast<int>(c), cells[c]);
    auto tick = [&](size_t done, size_t total) {
      progress.update((static_cast<double>(c) + static_cast<double>(done) / static_cast<double>(total)) /
                          static_cast<double>(runs),
                      (runs > 1 ? "cell " + std::to_string(c + 1) + "/" + std::to_string(runs) + ", " : std::string()) +
                          std::to_string(done) + "/" + std::to_string(total) + " objects");
    };
    const PvsResult r = source ? pvs(geometry, *source, objects, o, tick) : pvs(geometry, cells[c], objects, o, tick);
    for (const auto& e : r.entries) out.entry(source ? -1 : static_cast<int>(c), e);
    entries += static_cast<long>(r.entries.size());
    visible += r.visible;
    hidden += r.hidden;
    seconds += r.seconds;
  }
  progress.finish();
  if (!out_dir.empty()) {
    if (::unlink((out_dir + "/" + stem + ".done").c_str()) != 0 && errno != ENOENT)
      throw std::runtime_error(out_dir + "/" + stem + ".done: cannot remove the manifest of an earlier run");
    write_file_atomically(out_dir + "/" + data_name, buffer.str());
    write_file_atomically(out_dir + "/" + stem + ".done",
                          manifest_text("pvs", o.shard + 1, o.shards, data_name, entries, identity));
  }
  if (!args.has("quiet"))
    std::cerr << "psp pvs: " << visible << " VISIBLE, " << hidden << " HIDDEN of " << (visible + hidden)
              << " answers (" << objects.size() << " objects" << (runs > 1 ? ", " + std::to_string(runs) + " cells" : "")
              << (o.shards > 1 ? ", shard " + std::to_string(o.shard + 1) + "/" + std::to_string(o.shards) : "")
              << ") in " << seconds << " s\n";
  if (certifier) {
    if (!args.has("quiet"))
      std::cerr << "psp pvs: certify " << cert_dir << "/: " << certifier->written() << " object(s) written\n";
    const auto uncertified = certifier->uncertified();
    if (!uncertified.empty()) {
      std::cout.flush();
      std::cerr << "psp pvs: " << uncertified.size() << " object(s) with a fact that could not be certified, no files:";
      for (const auto& [c, k] : uncertified)
        std::cerr << ' ' << (c >= 0 ? "cell " + std::to_string(c) + " object " : std::string()) << k << " ("
                  << object_name(scene, static_cast<size_t>(k)) << ')';
      std::cerr << '\n';
      return kExitRejected;
    }
  }
  return kExitOk;
}

}  // namespace psp::cli
