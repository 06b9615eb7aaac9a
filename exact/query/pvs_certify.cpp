#include "exact/query/pvs_certify.hpp"

#include "exact/query/pvs_cell_files.hpp"
#include "exact/query/visible_files.hpp"

#include <algorithm>

namespace psp {

PvsCertifier::PvsCertifier(std::string dir, const Scene& scene) : dir_(std::move(dir)) {
  write_pvs_scene(dir_, visible_certificate_scene(scene));
}

std::function<void(PvsEntry&)> PvsCertifier::for_source(const Source& source) {
  return [this, source](PvsEntry& e) {
    const bool certified = e.answer.uncertified == 0;
    if (certified) write_pvs_object(dir_, e.object, visible_query_files(source, e.faces, e.answer));
    else remove_pvs_object(dir_, e.object);
    done(e, -1, certified);
  };
}

std::function<void(PvsEntry&)> PvsCertifier::for_cell(int index, const ViewCell& cell) {
  write_pvs_cell(dir_, index, cell);
  return [this, index, &cell](PvsEntry& e) {
    const bool certified = e.answer.uncertified == 0;
    if (certified) write_pvs_cell_object(dir_, index, e.object, pvs_cell_object_files(cell, e));
    else remove_pvs_cell_object(dir_, index, e.object);
    done(e, index, certified);
  };
}

void PvsCertifier::done(PvsEntry& e, int cell, bool certified) {
  std::string().swap(e.answer.certificate);  // written: the entry need not hold it
  std::vector<VisibleAnswer>().swap(e.face_answers);
  std::lock_guard<std::mutex> g(lock_);
  if (certified) ++written_;
  else uncertified_.emplace_back(cell, e.object);
}

long PvsCertifier::written() const {
  std::lock_guard<std::mutex> g(lock_);
  return written_;
}

std::vector<std::pair<int, int>> PvsCertifier::uncertified() const {
  std::lock_guard<std::mutex> g(lock_);
  auto u = uncertified_;
  std::sort(u.begin(), u.end());
  return u;
}

}  // namespace psp
