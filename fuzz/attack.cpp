#include "fuzz/attack.hpp"

#include "checker/checker.hpp"
#include "exact/core/atomic_file.hpp"
#include "fuzz/canonical.hpp"
#include "fuzz/certified.hpp"
#include "fuzz/families.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <sstream>

namespace psp::fuzz {

namespace {

using Clock = std::chrono::steady_clock;

// A file as lines of tokens (comments and blank lines are not kept: they
// mean nothing, and the readers skip them).
using Text = std::vector<std::vector<std::string>>;

Text split_text(const std::string& s) {
  Text t;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::vector<std::string> tok;
    std::string x;
    while (w >> x) tok.push_back(x);
    if (!tok.empty()) t.push_back(std::move(tok));
  }
  return t;
}

std::string join_text(const Text& t) {
  std::string s;
  for (const auto& l : t) {
    for (size_t i = 0; i < l.size(); ++i) s += (i ? " " : "") + l[i];
    s += '\n';
  }
  return s;
}

bool is_integer(const std::string& s) {
  size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  return i < s.size() && s.find_first_not_of("0123456789", i) == std::string::npos;
}

const std::vector<std::string>& keywords() {
  static const std::vector<std::string> k = {"i",    "l",     "r",        "s",     "cut",          "side",
                                             "drop", "node",  "empty",    "nonempty", "leaf",      "split",
                                             "end",  "zero",  "vleaf",    "piece-empty", "piece-nonempty",
                                             "records", "nodes", "separators", "visibility", "+", "-"};
  return k;
}

// A different value for one token, chosen by kind.
std::string replacement(const std::string& tok, SplitMix64& g) {
  if (tok == "+" || tok == "-") return g.uniform(0, 3) ? (tok == "+" ? "-" : "+") : keywords()[g.uniform(0, 22)];
  if (tok == "e" || tok == "n" || tok == "u") {
    const char* o[] = {"e", "n", "u"};
    std::string r;
    do r = o[g.uniform(0, 2)];
    while (r == tok);
    return r;
  }
  if (is_integer(tok)) {
    const Int v(tok[0] == '+' ? tok.substr(1) : tok);
    switch (g.uniform(0, 7)) {
      case 0: return Int(v + 1).get_str();
      case 1: return Int(v - 1).get_str();
      case 2: return Int(-v).get_str();
      case 3: return "0";
      case 4: return Int(v * 2).get_str();
      case 5: return std::to_string(g.uniform(0, 40));
      case 6: return "1000000000000000000000000000001";
      default: return Int(v + Int(g.uniform(2, 9))).get_str();
    }
  }
  if (auto slash = tok.find('/'); slash != std::string::npos) {
    return tok.substr(0, slash) + "1/" + tok.substr(slash + 1);  // numerator times ten plus one, roughly
  }
  if (auto colon = tok.find(':'); colon != std::string::npos) {  // a stab p:+
    if (g.uniform(0, 1)) return tok.substr(0, colon + 1) + (tok.back() == '+' ? "-" : "+");
    return std::to_string(g.uniform(0, 4)) + tok.substr(colon);
  }
  return keywords()[g.uniform(0, static_cast<std::int64_t>(keywords().size()) - 1)];
}

// Index of a random line whose first token is `key` (or -1).
long line_with(const Text& t, const std::string& key, SplitMix64& g) {
  std::vector<long> at;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i][0] == key) at.push_back(static_cast<long>(i));
  return at.empty() ? -1 : at[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(at.size()) - 1))];
}

long node_count(const Text& t) {
  for (const auto& l : t)
    if (l[0] == "nodes" && l.size() == 2 && is_integer(l[1])) return std::stol(l[1]);
  return 1;
}

struct Mutant {
  Text tree, cert;
};
using Operator = std::function<bool(Mutant&, SplitMix64&)>;  // false: not applicable

void token_edit(Text& t, SplitMix64& g) {
  auto& l = t[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(t.size()) - 1))];
  auto& x = l[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(l.size()) - 1))];
  x = replacement(x, g);
}
void line_delete(Text& t, SplitMix64& g) {
  t.erase(t.begin() + g.uniform(0, static_cast<std::int64_t>(t.size()) - 1));
}
void line_repeat(Text& t, SplitMix64& g) {
  const auto i = g.uniform(0, static_cast<std::int64_t>(t.size()) - 1);
  t.insert(t.begin() + i, t[static_cast<size_t>(i)]);
}
void line_swap(Text& t, SplitMix64& g, bool adjacent) {
  const auto i = g.uniform(0, static_cast<std::int64_t>(t.size()) - 1);
  const auto j = adjacent ? std::min<std::int64_t>(i + 1, static_cast<std::int64_t>(t.size()) - 1)
                          : g.uniform(0, static_cast<std::int64_t>(t.size()) - 1);
  std::swap(t[static_cast<size_t>(i)], t[static_cast<size_t>(j)]);
}

// One byte of the file's text set to another value (issue 10 found 4 of
// 300 such flips of a CG tree VERIFIED); the text is split again as the
// readers would see it.
void byte_flip(Text& t, SplitMix64& g) {
  std::string s = join_text(t);
  const char pool[] = "0123456789-+/ \nilresnu:#x";
  auto& c = s[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(s.size()) - 1))];
  c = g.uniform(0, 3) ? pool[g.uniform(0, static_cast<std::int64_t>(sizeof pool) - 2)]
                      : static_cast<char>(g.uniform(1, 255));
  t = split_text(s);
  if (t.empty()) t.push_back({"#"});
}

const std::vector<std::pair<std::string, Operator>>& operators() {
  static const std::vector<std::pair<std::string, Operator>> ops = {
      {"tree-field", [](Mutant& m, SplitMix64& g) { token_edit(m.tree, g); return true; }},
      {"tree-delete-line", [](Mutant& m, SplitMix64& g) { line_delete(m.tree, g); return true; }},
      {"tree-byte", [](Mutant& m, SplitMix64& g) { byte_flip(m.tree, g); return true; }},
      {"cert-byte", [](Mutant& m, SplitMix64& g) { byte_flip(m.cert, g); return true; }},
      {"tree-repeat-line", [](Mutant& m, SplitMix64& g) { line_repeat(m.tree, g); return true; }},
      {"tree-reorder", [](Mutant& m, SplitMix64& g) { line_swap(m.tree, g, false); return true; }},
      {"child-rewire",
       [](Mutant& m, SplitMix64& g) {
         const long i = line_with(m.tree, "i", g);
         if (i < 0) return false;
         m.tree[static_cast<size_t>(i)][static_cast<size_t>(g.uniform(3, 4))] =
             std::to_string(g.uniform(0, node_count(m.tree) - 1));
         return true;
       }},
      {"node-duplicate",  // one node's record copied over another's (same id kept)
       [](Mutant& m, SplitMix64& g) {
         const long a = line_with(m.tree, g.uniform(0, 1) ? "i" : "l", g), b = line_with(m.tree, g.uniform(0, 1) ? "i" : "l", g);
         if (a < 0 || b < 0 || a == b) return false;
         auto copy = m.tree[static_cast<size_t>(a)];
         copy[1] = m.tree[static_cast<size_t>(b)][1];
         m.tree[static_cast<size_t>(b)] = copy;
         return true;
       }},
      {"orphans",  // unreachable leaves appended, the count raised to match
       [](Mutant& m, SplitMix64& g) {
         long n = node_count(m.tree), k = g.uniform(1, 3) == 1 ? 1001 : g.uniform(1, 4);
         size_t at = 0;
         while (at < m.tree.size() && m.tree[at][0] != "records") ++at;
         for (long j = 0; j < k; ++j)
           m.tree.insert(m.tree.begin() + static_cast<long>(at++),
                         g.uniform(0, 1) ? std::vector<std::string>{"l", std::to_string(n + j), "e", "2", "0:+", "1:+"}
                                         : std::vector<std::string>{"l", std::to_string(n + j), "n", "0"});
         for (auto& l : m.tree)
           if (l[0] == "nodes") l[1] = std::to_string(n + k);
         return true;
       }},
      {"separator-swap",
       [](Mutant& m, SplitMix64& g) {
         const long i = line_with(m.tree, "s", g);
         if (i < 0) return false;
         auto& s = m.tree[static_cast<size_t>(i)];
         const int kind = static_cast<int>(g.uniform(0, 3));
         if (kind != 1) std::swap(s[2], s[3]);                      // polygons swapped
         if (kind >= 1)
           for (int c = 4; c < 7; ++c) s[static_cast<size_t>(c)] = Int(-Int(s[static_cast<size_t>(c)])).get_str();
         if (kind == 3) {  // another separator's plane
           const long j = line_with(m.tree, "s", g);
           for (int c = 2; c < 7; ++c) std::swap(s[static_cast<size_t>(c)], m.tree[static_cast<size_t>(j)][static_cast<size_t>(c)]);
         }
         return true;
       }},
      {"cert-field", [](Mutant& m, SplitMix64& g) { token_edit(m.cert, g); return true; }},
      {"cert-delete-line", [](Mutant& m, SplitMix64& g) { line_delete(m.cert, g); return true; }},
      {"cert-repeat-line", [](Mutant& m, SplitMix64& g) { line_repeat(m.cert, g); return true; }},
      {"cert-reorder", [](Mutant& m, SplitMix64& g) { line_swap(m.cert, g, g.uniform(0, 1)); return true; }},
      {"both-fields",  // a tree claim changed and a certificate fact with it
       [](Mutant& m, SplitMix64& g) {
         token_edit(m.tree, g);
         token_edit(m.cert, g);
         return true;
       }},
  };
  return ops;
}

// A hexagon inscribed in the window, in its plane and counter-clockwise
// from +z like it: a header that only a `source` line states.
Source inscribed_hexagon(const Window& w) {
  const Rat qx = (w.x1 - w.x0) / 4, my = (w.y0 + w.y1) / 2;
  return make_source({{w.x0 + qx, w.y0, w.z}, {w.x1 - qx, w.y0, w.z}, {w.x1, my, w.z},
                      {w.x1 - qx, w.y1, w.z}, {w.x0 + qx, w.y1, w.z}, {w.x0, my, w.z}});
}

std::vector<Trim> all_trims() { return {Trim::None, Trim::C, Trim::G, Trim::CG, Trim::V, Trim::CGV}; }

// The oracle in general: a VERIFIED file must mean the solver's tree of the
// scene for the window and trim the file states. A mutation may change both
// files' window alike, or rename the trim, and still be a right tree (a tiny
// scene's tree can be the same for a slightly different window).
bool solver_agrees(const Scene& scene, const std::string& tree) {
  std::istringstream in(tree);
  check::TreeFile f;
  try {
    f = check::read_tree_file(in, "tree");
  } catch (const std::exception&) {
    return false;
  }
  Trim trim;
  try {
    trim = parse_trim(f.trim);
  } catch (const std::exception&) {
    return false;
  }
  const CertifiedTree c = certified_tree(scene, f.source, trim);
  return c.ok && tree_meaning(tree, true) == tree_meaning(c.tree, f.has_records);
}

}  // namespace

AttackReport run_attack(const AttackOptions& o, std::ostream* progress, const volatile int* stop) {
  AttackReport r;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const std::vector<std::string> families = o.families.empty() ? family_names() : o.families;
  const std::vector<Trim> trims = o.trims.empty() ? all_trims() : o.trims;
  SplitMix64 g(o.seed * 0x9E3779B97F4A7C15ull + 3);
  double next_report = 10;
  auto save = [&](const std::string& tag, const Scene& scene, const Source& w, const std::string& tree,
                  const std::string& cert, const std::string& note) {
    r.failure_notes.push_back(tag + ": " + note);
    ++r.failures;
    if (o.out.empty()) return;
    const std::string dir = o.out + "/" + tag;
    make_directories(dir);
    write_file_atomically(dir + "/scene.off", to_off(scene, w));
    write_file_atomically(dir + "/tree.psptree", tree);
    write_file_atomically(dir + "/certificate.pspcert", cert);
    write_file_atomically(dir + "/note.txt", note + "\n");
  };
  auto stopped = [&] { return stop && *stop; };
  for (long k = 0; r.mutations < o.max_mutations && elapsed() < o.seconds && !stopped(); ++k) {
    const std::string& family = families[static_cast<size_t>(k) % families.size()];
    const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(k) / families.size();
    const FuzzScene fs = make_scene(family, seed, o.size);
    if (fs.scene.polygons.empty()) continue;
    ++r.scenes;
    // Every other scene's header is a general source (the checker's
    // `source K ...` line): a hexagon inscribed in the window.
    const bool general = (k + k / static_cast<long>(families.size())) % 2 == 1;  // alternate within each family too
    const Source source = general ? inscribed_hexagon(fs.window) : source_of(fs.window);
    r.source_headers += general;
    // The solver's tree of every trim first: the oracle compares a VERIFIED
    // mutation with the solver's tree of the trim the mutated file names.
    std::map<std::string, CertifiedTree> solver;
    std::map<std::string, std::pair<std::optional<std::string>, std::optional<std::string>>> meanings;
    for (const Trim t : all_trims()) {
      CertifiedTree c = certified_tree(fs.scene, source, t);
      if (!c.ok) continue;
      meanings[to_string(t)] = {tree_meaning(c.tree), tree_meaning(c.tree, false)};
      solver.emplace(to_string(t), std::move(c));
    }
    for (const Trim trim : trims) {
      if (r.mutations >= o.max_mutations || elapsed() >= o.seconds || stopped()) break;
      const std::string tname = to_string(trim);
      const auto found = solver.find(tname);
      if (found == solver.end()) {
        ++r.unsupported;
        continue;
      }
      const CertifiedTree& c = found->second;
      ++r.trees;
      const std::string tag = family + "-" + std::to_string(seed) + "-" + tname;
      auto check = [&](const std::string& tree, const std::string& cert) {
        std::istringstream t(tree), k2(cert);
        return check::check(fs.scene, t, "tree", &k2, "cert");
      };
      if (!check(c.tree, c.cert).verified) {
        save(tag + "-original", fs.scene, source, c.tree, c.cert, "the solver's own tree is not VERIFIED");
        continue;
      }
      const Mutant original{split_text(c.tree), split_text(c.cert)};
      const double tree_start = elapsed();
      for (long j = 0; j < o.per_tree && r.mutations < o.max_mutations && !stopped() &&
                       elapsed() - tree_start < o.per_tree_seconds;
           ++j) {
        const auto& [name, op] = operators()[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(operators().size()) - 1))];
        Mutant m = original;
        if (!op(m, g)) continue;
        const std::string tree = join_text(m.tree), cert = join_text(m.cert);
        ++r.mutations;
        ++r.by_operator[name];
        ++r.by_family[family];
        ++r.by_trim[tname];
        const auto t0 = Clock::now();
        const check::Verdict v = check(tree, cert);
        const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
        if (dt > r.max_check_seconds) {
          r.max_check_seconds = dt;
          r.slowest = tag + " " + name;
        }
        if (!v.verified) {
          ++r.rejected;
          continue;
        }
        const auto want = meanings.find(trim_named(tree));
        bool right = want != meanings.end() &&
                     tree_meaning(tree, true) == (has_records(tree) ? want->second.first : want->second.second);
        if (!right) right = solver_agrees(fs.scene, tree);  // another window or trim, stated in both files
        if (right) {
          ++r.verified_same;
          continue;
        }
        save(tag + "-" + std::to_string(j), fs.scene, source, tree, cert,
             "VERIFIED although the mutation (" + name + ") changed the tree's meaning");
      }
      if (progress && elapsed() > next_report) {
        next_report = elapsed() + 10;
        *progress << "attack: " << r.mutations << " mutations, " << r.trees << " trees, " << r.failures
                  << " failures, " << static_cast<long>(elapsed()) << " s\n";
        progress->flush();
      }
    }
  }
  r.seconds = elapsed();
  return r;
}

void print_report(std::ostream& out, const AttackReport& r) {
  out << "attack: " << r.mutations << " mutations of " << r.trees << " certified trees (" << r.scenes
      << " scenes, " << r.source_headers << " with a source header, " << r.unsupported
      << " scene/trim pairs unsupported), " << r.rejected << " REJECTED, "
      << r.verified_same << " VERIFIED with the same meaning, " << r.failures << " failures, " << r.seconds
      << " s\n";
  out << "slowest check: " << r.max_check_seconds << " s (" << r.slowest << ")\n";
  auto row = [&](const char* what, const std::map<std::string, long>& m) {
    out << what << ':';
    for (const auto& [k, n] : m) out << ' ' << k << '=' << n;
    out << '\n';
  };
  row("by operator", r.by_operator);
  row("by family", r.by_family);
  row("by trim", r.by_trim);
  for (const auto& f : r.failure_notes) out << "FAILURE " << f << '\n';
}

}  // namespace psp::fuzz
