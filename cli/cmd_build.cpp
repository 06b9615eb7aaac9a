// psp build SCENE.off | --random N --seed K  [--window ...|--source ...|--source-face K] [--trim ...] [--json]
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/json.hpp"
#include "cli/limits.hpp"
#include "cli/progress.hpp"
#include "cli/query_options.hpp"
#include "cli/scene_source.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/cpus.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/tree/tree_io.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace psp::cli {

namespace {

JsonObject counts(const TreeStats& s) {
  JsonObject j;
  j.add("leaves", s.leaves)
      .add("transparent_leaves", s.transparent_leaves)
      .add("nodes", s.nodes)
      .add("height", s.height);
  return j;
}

void make_directory(const std::string& dir) { make_directories(dir); }

// The --certify directory, when this run made it: removed again (if still
// empty) unless the certificate was written, so a failed run leaves nothing.
class NewDirectory {
 public:
  explicit NewDirectory(const std::string& dir) : dir_(dir) {
    struct stat st;
    created_ = ::stat(dir.c_str(), &st) != 0;
    make_directory(dir);
  }
  ~NewDirectory() {
    if (created_ && !keep_) ::rmdir(dir_.c_str());
  }
  void keep() { keep_ = true; }

 private:
  std::string dir_;
  bool created_ = false, keep_ = false;
};

// Writes DIR/scene.off and DIR/disagreements.jsonl (one leaf per line).
void write_disagreements(const std::string& dir, const Scene& scene, const Source& source,
                         const PipelineResult& r) {
  make_directory(dir);
  write_file_atomically(dir + "/scene.off", scene_off_with_header(scene, source));
  std::string lines;
  for (const auto& d : r.leaves.disagreements) {
    JsonObject j;  // docs/schemas/build-disagreement-line.schema.json
    j.add("version", kVersion).add("node", static_cast<long>(d.node))
        .add("path", node_path(r.tree, d.node))
        .add("reason", to_string(d.kind));
    lines += j.str() + "\n";
  }
  write_file_atomically(dir + "/disagreements.jsonl", lines);
}

}  // namespace

int cmd_build(int argc, char** argv) {
  std::vector<OptionSpec> specs = scene_options();
  const auto header_specs = header_options();
  specs.insert(specs.begin() + 4, header_specs.begin(), header_specs.end());  // after --window
  specs.insert(specs.end(), {
      {"json", false, "print one JSON object on stdout (docs/schemas/build.schema.json)"},
      {"trim", true, trim_options_list() + " (default none; psp tables)"},
      {"cut", true, "cut test: rays (default: signs over the cell's rays) or lp"},
      {"arith", true, "filtered (default: exact, float filters first), exact (GMP only) or double"},
      {"eps", true, "--arith double: sign tolerance on unit-scaled vectors (default 1e-9)"},
      {"no-lazy-dd", false, "compute every split's cells, even of leaves nobody looks at"},
      {"lp", true, "exact LP backend of --cut lp: simplex (default) or cgal"},
      {"no-witness-reuse", false, "--cut lp: solve every LP"},
      {"skeleton-census", false, "also run the paper's 1-skeleton test at every leaf and count where it is wrong"},
      {"no-skeleton", false, "the default (kept for old scripts): no 1-skeleton test"},
      {"disagreements", true, "write the scene and every skeleton disagreement to DIR (implies --skeleton-census)"},
      {"certify", true, "write DIR/scene.off, DIR/tree.psptree and DIR/certificate.pspcert"},
      {"threads", true, "grow subtrees on N threads (default: the CPUs this process may use; 1: serial); "
                        "the same tree and files for every N (a --certify build runs on one)"},
      {"quiet", false, "no progress on stderr"},
      {"help", false, "this help"},
  });
  const auto limit_specs = limit_options();
  specs.insert(specs.end() - 2, limit_specs.begin(), limit_specs.end());
  Args args("build", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp build SCENE.off|.obj|.ply|-|--random N [--seed K] [options]   (-: stdin)\n"
              << Args::usage(specs)
              << "The header: --window, --source or --source-face (one of them), else the scene's\n"
                 "psp-source comment, its psp-window comment, or the window below its bounding box.\n"
              << kExitCodesHelp
              << "Output files appear only on exit 0; --certify exits 1 and writes nothing when\n"
                 "some fact could not be certified.\n";
    return kExitOk;
  }
  // First, so that the memory cap covers everything the command does.
  const Limits limits = apply_limits(args);
  if (args.positional().size() > 1)
    throw UsageError("psp build: unexpected argument '" + args.positional()[1] + "'");
  PipelineOptions o;
  Trim mode;
  try {
    mode = parse_trim(args.get("trim", "none"));
    o.cut = parse_cut_method(args.get("cut", "rays"));
    o.lp = parse_lp_backend(args.get("lp", "simplex"));
    o.arith = parse_arith(args.get("arith", "filtered"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("psp build: ") + e.what());
  }
  o.witness_reuse = !args.has("no-witness-reuse");
  o.tolerance = args.get_double("eps", 1e-9);
  o.lazy_leaves = !args.has("no-lazy-dd");
  // The paper's 1-skeleton test is a diagnostic of its claim, never part of
  // an answer (issue 13): only when asked.
  o.leaves.skeleton = args.has("skeleton-census") || args.has("disagreements");
  if (o.leaves.skeleton && args.has("no-skeleton"))
    throw UsageError("psp build: give one of --skeleton-census (or --disagreements) and --no-skeleton");
  o.leaves.emptiness = true;
  o.budget = limits.budget;
  o.threads = static_cast<int>(args.get_int("threads", std::min(available_cpus(), 256), 1, 256));
  Watchdog watchdog;  // the time limit of the phases after the build (trims)
  if (limits.seconds > 0)
    watchdog.arm(limits.budget.deadline + std::chrono::seconds(1),
                 "psp build: stopped: the time limit (--time-limit " + args.get("time-limit") +
                     ") ran out; nothing written\n");
  const Scene scene = load_scene(args);
  const Source source = choose_source(args, scene);  // a window: its source_of()
  const std::optional<Window> window = window_of(source);

  Progress progress("build", !args.has("quiet"));
  o.progress = [&](long nodes, double fraction) {
    progress.update(fraction, std::to_string(nodes) + " nodes");
  };
  // The certificate streams into a temporary file beside its target; it and
  // the scene and tree files are renamed into place together only when every
  // fact was certified. Otherwise (or on any error, a limit, a signal) the
  // temporaries are removed: the directory never holds a certificate that
  // claims more than was proven.
  const std::string cert_dir = args.get("certify");
  std::unique_ptr<NewDirectory> cert_dir_guard;
  std::unique_ptr<TemporaryFile> cert;
  if (!cert_dir.empty()) {
    cert_dir_guard = std::make_unique<NewDirectory>(cert_dir);
    cert = std::make_unique<TemporaryFile>(cert_dir + "/certificate.pspcert");
    o.certificate = &cert->stream();
    o.certificate_open = mode == Trim::V || mode == Trim::CGV;
  }
  PipelineResult r;
  try {
    r = build_tree(scene, source, o);
  } catch (const BuildLimitExceeded& e) {
    progress.finish();
    throw LimitError("psp build: stopped: " + std::string(e.what()) +
                     (args.has("max-nodes") ? " (--max-nodes " + args.get("max-nodes") + ")" : "") +
                     (args.has("time-limit") ? " (--time-limit " + args.get("time-limit") + ")" : "") +
                     "; nothing written");
  }
  progress.finish();
  CertificateStats vcert;
  const TrimResult t = timed_trim(r.tree, mode, o.certificate_open ? &cert->stream() : nullptr, &vcert);
  watchdog.disarm();  // from here on only files are written
  const long uncertified = r.certificate.uncertified + vcert.uncertified;
  const bool certified = cert_dir.empty() || uncertified == 0;
  if (!cert_dir.empty() && certified) {
    TemporaryFile scene_file(cert_dir + "/scene.off"), tree_file(cert_dir + "/tree.psptree");
    scene_file.stream() << scene_off_with_header(scene, source);
    tree_file.stream() << tree_text(t.tree, mode, mode == Trim::None);
    TemporaryFile* const files[] = {&scene_file, &tree_file, cert.get()};
    commit_together(cert_dir, files, 3);
    cert_dir_guard->keep();
  } else if (cert) {
    cert->discard();
  }
  const TreeStats before = r.tree.stats(), after = t.tree.stats();
  if (certified && args.has("disagreements"))
    write_disagreements(args.get("disagreements"), scene, source, r);

  if (args.has("json")) {
    JsonObject j = json_document("build");
    j.add("scene", scene.source)
        .raw("window", window ? json_quote(to_string(*window)) : "null")
        .add("source", to_string(source))
        .add("faces", static_cast<long>(scene.polygons.size()))
        .add("lines_inserted", static_cast<long>(r.tree.lines.size()))
        .add("trim", to_string(mode))
        .add("leaves", after.leaves)
        .add("transparent_leaves", after.transparent_leaves)
        .add("nodes", after.nodes)
        .add("height", after.height)
        .add("untrimmed", counts(before))
        .add("build_seconds", r.build_seconds)
        .add("threads", static_cast<long>(r.threads))
        .add("trim_seconds", t.seconds)
        .add("cut", to_string(o.cut))
        .add("arith", to_string(o.arith))
        .add("signs_filtered", r.signs.filtered)
        .add("signs_exact", r.signs.exact)
        .add("fixed_width_fallbacks", r.signs.fixed_width_fallbacks)
        .add("skipped_splits", r.skipped_splits)
        .add("cut_tests", r.cut_tests)
        .add("lp_calls", r.lp_calls)
        .add("dd_steps", r.dd_steps)
        .add("empty_leaves", r.leaves.empty_leaves)
        .add("boundary_only_leaves", r.leaves.touching_leaves)
        .raw("skeleton_census", o.leaves.skeleton ? "true" : "false");
    if (o.leaves.skeleton)
      j.add("skeleton_disagreements", static_cast<long>(r.leaves.disagreements.size()))
          .add("skeleton_not_applicable", r.leaves.skeleton_not_applicable);
    else
      j.raw("skeleton_disagreements", "null").raw("skeleton_not_applicable", "null");
    j
        .add("leaf_analysis_seconds", r.leaves.seconds);
    if (!cert_dir.empty()) {
      JsonObject c;
      c.add("dir", cert_dir)
          .add("written", certified)
          .add("cut", r.certificate.cut)
          .add("side", r.certificate.side)
          .add("drop", r.certificate.drop)
          .add("nonempty", r.certificate.nonempty)
          .add("empty", r.certificate.empty)
          .add("empty_splits", r.certificate.empty_splits)
          .add("zero", r.certificate.zero)
          .add("uncertified", uncertified)
          .add("uncertified_lines", r.certificate.uncertified_lines)
          .add("uncertified_farkas", r.certificate.uncertified_farkas)
          .add("uncertified_empty", r.certificate.uncertified_empty)
          .add("seconds", r.certificate.seconds);
      if (o.certificate_open)
        c.add("visibility_cut", vcert.cut).add("visibility_side", vcert.side)
            .add("visibility_nonempty", vcert.nonempty).add("visibility_empty", vcert.empty);
      j.add("certificate", c);
    }
    if (mode == Trim::V || mode == Trim::CGV) {
      JsonObject v;
      v.add("leaves_split", t.visibility.leaves_split)
          .add("separator_splits", t.visibility.separator_splits)
          .add("empty_pieces", t.visibility.empty_pieces)
          .add("cyclic_pieces", t.visibility.cyclic_pieces)
          .add("real_splits", t.visibility.real_splits)
          .add("merges", t.visibility.merges)
          .add("separators", static_cast<long>(t.tree.separators.size()));
      j.add("visibility", v);
    }
    if (o.cut == CutMethod::Lp)
      j.add("lp_backend", to_string(o.lp)).add("cuts_decided_by_witnesses", r.cuts_decided_by_witnesses);
    std::cout << j.str() << std::endl;
  } else {
    std::printf("scene   %s (%zu faces, %zu edge lines)\n", scene.source.c_str(),
                scene.polygons.size(), r.tree.lines.size());
    if (window) std::printf("window  %s\n", to_string(*window).c_str());
    else std::printf("source  %s\n", to_string(source).c_str());
    std::printf("tree    %ld nodes, %ld leaves (%ld transparent), height %d\n", before.nodes,
                before.leaves, before.transparent_leaves, before.height);
    if (mode != Trim::None)
      std::printf("trim %-3s %ld nodes, %ld leaves (%ld transparent), height %d\n",
                  to_string(mode).c_str(), after.nodes, after.leaves, after.transparent_leaves,
                  after.height);
    std::printf("leaves  %ld empty (no real line inside), %ld of them touch the quadric\n",
                r.leaves.empty_leaves, r.leaves.touching_leaves);
    if (o.leaves.skeleton)
      std::printf("1-skel  %zu leaves where the paper's 1-skeleton test disagrees\n",
                  r.leaves.disagreements.size());
    std::printf("build   %.3f s (%s cut test: %ld tests, %ld LP solves, %ld DD steps)\n",
                r.build_seconds, to_string(o.cut).c_str(), r.cut_tests, r.lp_calls, r.dd_steps);
    if (!cert_dir.empty())
      std::printf("certify %s/: %ld cut, %ld side, %ld drop, %ld nonempty, %ld empty facts "
                  "(%ld uncertified), %.3f s\n",
                  cert_dir.c_str(), r.certificate.cut, r.certificate.side, r.certificate.drop,
                  r.certificate.nonempty, r.certificate.empty,
                  uncertified, r.certificate.seconds);
    if (mode == Trim::V || mode == Trim::CGV)
      std::printf("visible %ld leaves split by %ld separator splits (%ld empty pieces), %ld merges\n",
                  t.visibility.leaves_split, t.visibility.separator_splits, t.visibility.empty_pieces,
                  t.visibility.merges);
  }
  if (!certified) {
    std::cout.flush();
    std::fflush(stdout);
    const long lines = r.certificate.uncertified_lines + vcert.uncertified_lines,
               farkas = r.certificate.uncertified_farkas + vcert.uncertified_farkas,
               empty = r.certificate.uncertified_empty + vcert.uncertified_empty;
    std::cerr << "psp build: " << uncertified << (uncertified == 1 ? " fact" : " facts")
              << " could not be certified (real lines " << lines << ", Farkas combinations " << farkas
              << ", emptiness proofs " << empty << ", other " << uncertified - lines - farkas - empty
              << "); no certificate written to " << cert_dir << "/\n";
    return kExitRejected;  // an answer: this tree is not certified
  }
  return kExitOk;
}

}  // namespace psp::cli
