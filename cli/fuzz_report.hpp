// What a `psp fuzz` campaign found, and its three reports: the table for
// people, the summary JSON (docs/schemas/fuzz.schema.json) and JUnit XML
// for CI systems (one testsuite per family, one testcase per scene).
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace psp::cli {

struct FamilyStats {
  long scenes = 0, float_trees = 0, float_trims = 0, float_errors = 0, exact_failures = 0;
  long visibility = 0;  // scenes whose CGV tree was certified and checked
  long decisions = 0, wrong_decisions = 0;
  std::map<std::string, long> degenerate;  // kind -> scenes with it
};

// One scene of the campaign.
struct FuzzSceneRecord {
  std::string family;
  std::uint64_t seed = 0;
  double seconds = 0;
  long nodes = 0;
  std::string exact_failure;     // empty: none (a failure is a bug)
  bool float_differs = false;    // the float build threw or built another tree (a finding)
  std::string first_difference;
  std::string reproducer;        // the exact failure's .off file, when one was written
  std::string float_reproducer;  // the float finding's
};

struct FuzzCampaign {
  std::vector<std::string> families;      // in the order they were run
  std::map<std::string, FamilyStats> stats;
  std::vector<FuzzSceneRecord> scenes;
  std::uint64_t seed = 1;
  int size = 4;
  double eps = 1e-9, seconds = 0;
  bool certify = true;
  std::string out;                        // where findings go
  std::string shard;                      // "i/N" under --shard, else ""
  long bugs() const;
};

void print_fuzz_table(std::FILE* to, const FuzzCampaign& c);
std::string fuzz_summary_json(const FuzzCampaign& c);
std::string fuzz_junit(const FuzzCampaign& c);

}  // namespace psp::cli
