#include "checker/report.hpp"

#include "checker/checker.hpp"
#include "checker/cone_check.hpp"

#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace psp::check {

namespace {
std::string quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}
}  // namespace

int main_with_args(const char* program, int argc, char** argv, int first) {
  std::vector<std::string> files;
  bool json = false, cone = false;
  for (int i = first; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json")) json = true;
    else if (!std::strcmp(argv[i], "--cone")) cone = true;
    else if (!std::strcmp(argv[i], "--help")) {
      std::cout << "usage: " << program << " SCENE TREE [CERT] [--json]\n"
                << "       " << program << " --cone CONE.pspcone [--json]\n"
                << "Re-derives the PSP tree of SCENE from the certificate CERT and checks that\n"
                << "TREE (docs/tree-format.md) is it; or checks a cone file's claim\n"
                << "(docs/cone-format.md). Exit 0 only when verified.\n";
      return 0;
    } else files.push_back(argv[i]);
  }
  if (cone) {
    if (files.size() != 1) {
      std::cerr << program << ": usage: " << program << " --cone CONE.pspcone\n";
      return 2;
    }
    std::ifstream in(files[0]);
    if (!in) {
      std::cout << "REJECTED: " << files[0] << ": cannot open the cone file\n";
      return 1;
    }
    const Verdict v = check_cone(in, files[0]);
    std::cout << v.message << '\n';
    return v.verified ? 0 : 1;
  }
  if (files.size() < 2 || files.size() > 3) {
    std::cerr << program << ": usage: " << program << " SCENE TREE [CERT] [--json]\n";
    return 2;
  }
  Scene scene;
  try {
    scene = read_scene(files[0]);
  } catch (const std::exception& e) {
    std::cout << "REJECTED: " << e.what() << '\n';
    return 1;
  }
  std::ifstream tree(files[1]);
  if (!tree) {
    std::cout << "REJECTED: " << files[1] << ": cannot open the tree file\n";
    return 1;
  }
  std::ifstream cert;
  if (files.size() == 3) {
    cert.open(files[2]);
    if (!cert) {
      std::cout << "REJECTED: " << files[2] << ": cannot open the certificate\n";
      return 1;
    }
  }
  const Verdict v = check(scene, tree, files[1], files.size() == 3 ? &cert : nullptr,
                          files.size() == 3 ? files[2] : "");
  std::cout << v.message << '\n';
  if (json) {
    std::ostringstream j;
    j << "{\"verified\": " << (v.verified ? "true" : "false") << ", \"message\": " << quote(v.message)
      << ", \"nodes\": " << v.nodes << ", \"leaves\": " << v.leaves
      << ", \"certified_empty_leaves\": " << v.certified_empty_leaves
      << ", \"certified_nonempty_leaves\": " << v.certified_nonempty_leaves
      << ", \"degenerate_incidences\": " << v.degenerate_incidences << ", \"facts\": {";
    bool firstf = true;
    for (const auto& [k, n] : v.facts) {
      j << (firstf ? "" : ", ") << quote(k) << ": " << n;
      firstf = false;
    }
    j << "}, \"seconds\": " << v.seconds << "}";
    std::cout << j.str() << '\n';
  }
  return v.verified ? 0 : 1;
}

}  // namespace psp::check
