// Writing a certified PVS as it is answered: the PvsOptions::answered hook
// of `psp pvs --certify DIR`, the C++ API's pvs_certified and Python's
// psp.pvs(..., certify=DIR) -- one implementation for the three.
//
// Each object's proof goes to DIR the moment it is answered (atomically,
// exact/query/visible_files.hpp and pvs_cell_files.hpp) and is then
// dropped from the entry, so a large PVS never holds every proof at once.
// An object with a fact that could not be certified gets no files (an
// earlier run's are removed) and is listed in uncertified().
#pragma once

#include "exact/core/query_scenes.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"
#include "exact/query/pvs.hpp"

#include <functional>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace psp {

class PvsCertifier {
 public:
  // Writes DIR/scene.off (throws std::invalid_argument when DIR holds
  // another scene's PVS).
  PvsCertifier(std::string dir, const Scene& scene);

  // The hook for the PVS of one source.
  std::function<void(PvsEntry&)> for_source(const Source& source);
  // The hook for view cell `index` of a grid (writes its cell.pspcell now).
  // The cell must outlive the hook.
  std::function<void(PvsEntry&)> for_cell(int index, const ViewCell& cell);

  long written() const;
  // (cell, object) of every object left without files; cell -1 for a single
  // source. Sorted.
  std::vector<std::pair<int, int>> uncertified() const;

 private:
  void done(PvsEntry& e, int cell, bool certified);
  std::string dir_;
  mutable std::mutex lock_;
  long written_ = 0;
  std::vector<std::pair<int, int>> uncertified_;
};

}  // namespace psp
