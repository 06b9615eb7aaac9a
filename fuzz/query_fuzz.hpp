// The from-region query campaign (psp fuzz --query, issue 12): random
// query scenes -- every adversarial aperture in random poses, random
// triangles seen from random source polygons, walls piercing a target
// square (whose proofs cut the target: format 1.1), polygons in the
// target's own plane (ties: duplicates, covers, overlaps, shared edges),
// small terrains and cities --
// answered by psp::visible / psp::pvs and checked against what needs none
// of their code:
//   * the answer an aperture has by construction (docs/query-scenes.md);
//   * every VISIBLE witness, by exact closed ray shooting (ray_shoot.hpp);
//   * sampled segments from the source to the target (uniform, and aimed
//     just past occluder edges): one that exact ray shooting finds clear
//     proves VISIBLE (its open neighbourhood of lines is free), so a HIDDEN
//     answer with such a sample is wrong;
//   * the same answer with shaft culling, early exit and back faces off;
//   * every answer's certificate (psp visible --certify's texts), verified
//     by the independent checker (checker/visible_check.hpp) from the texts.
// Any disagreement is a finding; the campaign's exit code is 1 then.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace psp::fuzz {

struct QueryFuzzOptions {
  std::uint64_t seed = 1;
  long max_cases = 200;   // cases (0: until the time runs out)
  double seconds = 60;    // at most this long
  int samples = 200;      // sampled segments per target
  bool certify = true;    // certify every answer and check it with the independent checker
};

struct QueryFinding {
  std::string kind;  // "answer", "witness", "sample", "switch", "certificate", "error"
  std::string what;  // the case and what disagreed, for people
};

struct QueryFuzzReport {
  long cases = 0, targets = 0, visible = 0, hidden = 0, known = 0, samples = 0, free_samples = 0;
  long visible_sampled = 0;  // VISIBLE answers a clear sampled segment confirms (the sampler's power)
  long certificates = 0, certificate_bytes = 0;  // checked by the independent checker
  long cut_certificates = 0;  // ... of them with a target face cut by a crossing occluder (format 1.1)
  long tie_certificates = 0;  // ... of them with a line blocked by a polygon in the target's plane (a tie)
  std::vector<QueryFinding> findings;
  double seconds = 0;
};

// progress(cases done, of): after each case.
QueryFuzzReport query_fuzz(const QueryFuzzOptions& options,
                           const std::function<void(long, long)>& progress = {});

}  // namespace psp::fuzz
