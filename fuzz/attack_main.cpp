// psp-attack: the adversarial campaign against the checker (fuzz/attack.hpp).
//   psp-attack [--mutations N] [--seconds S] [--seed K] [--size N] [--per-tree N]
//              [--families a,b] [--trims none,c,...] [--out DIR]
// Exit 0 when no mutation fooled the checker, 1 when one did, 2 on bad usage.
#include "fuzz/attack.hpp"

#include "exact/core/atomic_file.hpp"
#include "exact/core/exit_codes.hpp"
#include "fuzz/oracle_cases.hpp"

#include <csignal>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

namespace {

volatile int g_stop = 0;  // SIGINT/SIGTERM: finish the current check, then report
extern "C" void on_signal(int) { g_stop = 1; }

std::vector<std::string> list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  psp::fuzz::AttackOptions o;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--mutations") o.max_mutations = std::stol(value());
      else if (a == "--seconds") o.seconds = std::stod(value());
      else if (a == "--seed") o.seed = std::stoull(value());
      else if (a == "--size") o.size = std::stoi(value());
      else if (a == "--per-tree") o.per_tree = std::stol(value());
      else if (a == "--per-tree-seconds") o.per_tree_seconds = std::stod(value());
      else if (a == "--families") o.families = list(value());
      else if (a == "--trims")
        for (const auto& t : list(value())) o.trims.push_back(psp::parse_trim(t));
      else if (a == "--out") o.out = value();
      else if (a == "--write-corpus") {
        // The seed inputs of the fuzz_checker target, one per oracle case.
        const std::string dir = value();
        psp::make_directories(dir);
        for (size_t k = 0; k < psp::fuzz::oracle_cases().size(); ++k)
          if (psp::fuzz::oracle_cases()[k].solver.ok)
            psp::write_file_atomically(dir + "/case" + std::to_string(k) + ".bin", psp::fuzz::oracle_input(k));
        return psp::kExitOk;
      }
      else if (a == "--help") {
        std::cout << "usage: psp-attack [--mutations N] [--seconds S] [--seed K] [--size N] [--per-tree N] [--per-tree-seconds S]\n"
                     "                  [--families a,b] [--trims none,c,g,cg,v,cgv] [--out DIR]\n"
                     "       psp-attack --write-corpus DIR   (seed inputs of the fuzz_checker target)\n"
                     "Mutates certified trees and certificates and checks each; exit 1 if a mutation\n"
                     "that changes the tree's meaning is VERIFIED (written to DIR).\n";
        return psp::kExitOk;
      } else throw std::invalid_argument("unknown option " + a);
    }
  } catch (const std::exception& e) {
    std::cerr << "psp-attack: " << e.what() << '\n';
    return psp::kExitUsage;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto r = psp::fuzz::run_attack(o, &std::cerr, &g_stop);
  psp::fuzz::print_report(std::cout, r);
  return r.failures ? psp::kExitRejected : psp::kExitOk;  // docs/exit-codes.md
}
