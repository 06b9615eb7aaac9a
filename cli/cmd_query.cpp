// psp query SCENE --line px,py,pz,qx,qy,qz   |   psp query SCENE --batch < lines.jsonl
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/input.hpp"
#include "cli/json.hpp"
#include "cli/query_options.hpp"
#include "cli/scene_source.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/json_read.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tree/query.hpp"

#include <iostream>
#include <sstream>

namespace psp::cli {

namespace {

std::pair<Point3, Point3> parse_line_text(const std::vector<std::string>& parts, const std::string& where) {
  if (parts.size() != 6) throw std::invalid_argument(where + ": a line needs six numbers px,py,pz,qx,qy,qz");
  Rat v[6];
  for (int i = 0; i < 6; ++i) {
    auto r = parse_rational(parts[static_cast<size_t>(i)]);
    if (!r.ok) throw std::invalid_argument(where + ": " + r.error);
    v[i] = r.value;
  }
  return {Point3{v[0], v[1], v[2]}, Point3{v[3], v[4], v[5]}};
}

// docs/schemas/query.schema.json; `j` holds the document's head.
std::string answer(JsonObject j, const PspTree& tree, const Scene& scene, const Point3& p, const Point3& q) {
  const QueryResult r = query_line(tree, scene, p, q);
  std::ostringstream line;
  line << p << "->" << q;
  j.add("line", line.str())
      .add("through_window", r.through_window)
      .add("in_tree", r.in_tree)
      .add("on_boundary", r.on_boundary);
  // No leaf outside the tree's domain or on a split hyperplane.
  if (r.leaf >= 0) j.add("leaf", static_cast<long>(r.leaf)).add("path", r.path);
  else j.raw("leaf", "null").raw("path", "null");
  std::string hits = "[";
  for (size_t i = 0; i < r.stabbed.size(); ++i) {
    JsonObject h;
    h.add("polygon", r.stabbed[i].polygon).add("direction", r.stabbed[i].direction).add("t", to_string(r.stabbed[i].t));
    hits += (i ? ", " : "") + h.str();
  }
  j.raw("stabbed", hits + "]");
  if (r.visible) j.add("visible", *r.visible);
  else j.raw("visible", "null");
  if (r.visible_tie) j.add("visible_tie", true);
  if (r.leaf_visible) {
    if (*r.leaf_visible >= 0) j.add("leaf_visible", *r.leaf_visible);
    else j.raw("leaf_visible", "null");
  }
  return j.str();
}

// One line of stdin, at most `limit` bytes (without the newline), so that
// endless input without newlines (`< /dev/zero`) cannot grow memory.
enum class LineRead { Line, End, TooLong };
LineRead read_line(std::streambuf& in, std::string& line, size_t limit, bool& has_nul) {
  line.clear();
  has_nul = false;
  for (;;) {
    const int c = in.sbumpc();
    if (c == std::char_traits<char>::eof()) return line.empty() && !has_nul ? LineRead::End : LineRead::Line;
    if (c == '\n') return LineRead::Line;
    if (line.size() >= limit) return LineRead::TooLong;
    has_nul = has_nul || c == 0;
    line.push_back(static_cast<char>(c));
  }
}

constexpr size_t kMaxLine = size_t{1} << 20;  // 1 MiB: far beyond any line of six rationals

}  // namespace

int cmd_query(int argc, char** argv) {
  std::vector<OptionSpec> specs = scene_options();
  const auto header_specs = header_options();
  specs.insert(specs.begin() + 4, header_specs.begin(), header_specs.end());  // after --window
  specs.insert(specs.end(), {
      {"line", true, "px,py,pz,qx,qy,qz: the directed line p -> q (exact rationals)"},
      {"batch", false, "read JSON lines {\"line\": [px,py,pz,qx,qy,qz]} on stdin, answer each"},
      {"json", false, "the output is JSON anyway (accepted for uniformity)"},
      {"trim", true, "query the none (default), c, g, cg, v or cgv tree"},
      {"help", false, "this help"},
  });
  Args args("query", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp query SCENE --line px,py,pz,qx,qy,qz\n       psp query SCENE --batch < lines.jsonl\n"
                 "SCENE may be - (stdin), but not with --batch, which reads stdin.\n"
              << Args::usage(specs)
              << "The tree's header: as psp build's (--window, --source, --source-face, the scene's comments).\n"
                 "A line through the window or source along n_S (in_tree) gets its leaf; any other line\n"
                 "gets \"leaf\": null,\n"
                 "its stabbed polygons from its own edge-line signs, and \"visible\": null.\n"
                 "--batch: JSON Lines out, one per input line (docs/schemas/query-batch-line.schema.json);\n"
                 "lines of at most 1 MiB, no NUL bytes; a bad line gets {\"error\": ...} and the\n"
                 "exit code 2 (a too long line also stops the reading).\n"
              << kExitCodesHelp;
    return kExitOk;
  }
  if (!args.has("line") && !args.has("batch")) throw UsageError("psp query: give --line or --batch");
  if (args.has("line") && args.has("batch")) throw UsageError("psp query: give --line or --batch, not both");
  if (args.has("batch") && !args.positional().empty())
    claim_stdin("query", {{"the scene", args.positional()[0]}, {"--batch", "-"}});
  const Scene scene = load_scene(args);
  const Source source = choose_source(args, scene);
  Trim mode;
  try {
    mode = parse_trim(args.get("trim", "none"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("psp query: ") + e.what());
  }
  PipelineOptions o;
  o.leaves.skeleton = false;
  const PspTree tree = trim(build_tree(scene, source, o).tree, mode);
  if (args.has("line")) {
    std::vector<std::string> parts;
    std::stringstream ss(args.get("line"));
    std::string item;
    while (std::getline(ss, item, ',')) parts.push_back(item);
    try {
      const auto [p, q] = parse_line_text(parts, "--line");
      std::cout << answer(json_document("query"), tree, scene, p, q) << std::endl;
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("psp query: ") + e.what());
    }
    return kExitOk;
  }
  // JSON Lines: each line carries the version, as every JSON output does.
  std::string text;
  int number = 0, errors = 0;
  auto error_line = [&](const std::string& what) {
    JsonObject j;
    j.add("version", kVersion).add("error", "stdin:" + std::to_string(number) + ": " + what);
    std::cout << j.str() << '\n';
    ++errors;
  };
  std::streambuf& in = *std::cin.rdbuf();
  for (;;) {
    bool has_nul = false;
    const LineRead got = read_line(in, text, kMaxLine, has_nul);
    if (got == LineRead::End) break;
    ++number;
    if (got == LineRead::TooLong) {  // no way to resynchronise: stop here
      const std::string what = "line longer than " + std::to_string(kMaxLine) + " bytes";
      error_line(what);
      std::cerr << "psp query: stdin:" << number << ": " << what << "; stopped reading\n";
      break;
    }
    if (has_nul) {
      error_line("a NUL byte in the line");
      continue;
    }
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const JsonValue v = parse_json(text);
      const JsonValue& l = v["line"];
      if (l.kind != JsonValue::Kind::Array) throw std::invalid_argument("\"line\" must be an array");
      std::vector<std::string> parts;
      for (const auto& x : l.items) parts.push_back(x.text);  // numbers keep their exact text
      const auto [p, q] = parse_line_text(parts, "\"line\"");
      JsonObject head;
      head.add("version", kVersion);
      std::cout << answer(head, tree, scene, p, q) << '\n';
    } catch (const std::exception& e) {
      error_line(e.what());
    }
  }
  std::cout.flush();
  return errors ? kExitUsage : kExitOk;  // a malformed line is malformed input
}

}  // namespace psp::cli
