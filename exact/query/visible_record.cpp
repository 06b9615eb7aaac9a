#include "exact/query/visible_record.hpp"

#include <algorithm>

namespace psp {

void VisibleRecorder::begin_piece() {
  done_ += out_.str();
  out_.str("");
  out_.clear();
  at_piece_ = cells_.stats;
}

void VisibleRecorder::discard_piece() {
  out_.str("");
  out_.clear();
  cells_.stats = at_piece_;
}

void VisibleRecorder::cut(int face, int polygon, const Vec3& n, const Rat& c) {
  done_ += out_.str();
  out_.str("");
  out_.clear();
  done_ += "cut " + std::to_string(face) + ' ' + std::to_string(polygon) + ' ' + to_string(n.x) + ' ' +
           to_string(n.y) + ' ' + to_string(n.z) + ' ' + to_string(c) + '\n';
  at_piece_ = cells_.stats;
}

void VisibleRecorder::begin_tree(int face, int sigma) {
  out_ << "tree " << face << ' ' << (sigma > 0 ? '+' : '-') << '\n';
}

void VisibleRecorder::root_infeasible(const std::vector<Vec6<Int>>& rows) {
  // Gordan: the open cone {a_t . x > 0} is empty iff some lambda >= 0, not
  // zero, has sum lambda_t a_t = 0; then some -a_j is a combination of the
  // others with lambda_j > 0. Try each j.
  for (size_t j = 0; j < rows.size(); ++j) {
    std::vector<Vec6<Int>> others;
    std::vector<size_t> tag;
    for (size_t t = 0; t < rows.size(); ++t)
      if (t != j) others.push_back(rows[t]), tag.push_back(t);
    const auto r = farkas_combination(others, negated(rows[j]));
    if (!r) continue;
    std::string terms = " " + std::to_string(j) + " " + r->denominator.get_str();
    int k = 1;
    for (size_t i = 0; i < r->lambda.size(); ++i)
      if (r->lambda[i] != 0) terms += " " + std::to_string(tag[i]) + " " + r->lambda[i].get_str(), ++k;
    out_ << "infeasible " << k << terms << '\n';
    return;
  }
  ++cells_.stats.uncertified;
  ++cells_.stats.uncertified_farkas;
  out_ << "infeasible 0\n";  // rejected by the checker
}

void VisibleRecorder::split(const Vec6<Int>& g) { out_ << "split " << ints(g) << '\n'; }

std::string VisibleRecorder::farkas(const Cone<Int>& cell, const Vec6<Int>& target) {
  ++cells_.stats.side;
  return cells_.farkas(cell, target);
}

void VisibleRecorder::blocked(const Cone<Int>& cell, int polygon, const Polygon& shape,
                              const std::vector<Vec6<Int>>& edges, const Vec6<Int>& separator) {
  const int s = classify(cell, Hyperplane<Int>(edges[0])) == Side::Positive ? 1 : -1;
  // The plane n . x = c through the occluder's highest vertex along n: the
  // separator puts the occluder below, the face above.
  auto along = [&](const Point3& v) -> Rat {
    return Rat(separator[0]) * v.x + Rat(separator[1]) * v.y + Rat(separator[2]) * v.z;
  };
  Rat c = along(shape.vertices[0]);
  for (const auto& v : shape.vertices) c = std::max(c, along(v));
  out_ << "blocked " << polygon << ' ' << (s > 0 ? '+' : '-') << ' ' << separator[0] << ' ' << separator[1] << ' '
       << separator[2] << ' ' << to_string(c) << '\n';
  for (size_t i = 0; i < edges.size(); ++i)
    out_ << "side " << i << ' ' << farkas(cell, s > 0 ? edges[i] : negated(edges[i])) << '\n';
  out_ << "before " << farkas(cell, separator) << '\n';
}

void VisibleRecorder::blocked_tie(const Cone<Int>& cell, int polygon, const std::vector<Vec6<Int>>& edges) {
  const int s = classify(cell, Hyperplane<Int>(edges[0])) == Side::Positive ? 1 : -1;
  out_ << "blocked " << polygon << ' ' << (s > 0 ? '+' : '-') << " tie\n";
  for (size_t i = 0; i < edges.size(); ++i)
    out_ << "side " << i << ' ' << farkas(cell, s > 0 ? edges[i] : negated(edges[i])) << '\n';
}

void VisibleRecorder::empty(const Cone<Int>& cell, const EmptinessResult<Int>& r) {
  if (r.verdict != Emptiness::Empty) {
    ++cells_.stats.uncertified;
    ++cells_.stats.uncertified_empty;
    out_ << "unknown\n";  // rejected by the checker
    return;
  }
  std::optional<Vec6<Int>> zero;
  if (r.zero) zero = primitive_integer_multiple(*r.zero);
  long splits = 0;
  out_ << "empty " << cell.facet_count();
  for (const int tag : cell.facet_tags) out_ << ' ' << tag;
  out_ << ' ' << cells_.empty(cell, r.q_sign, zero, splits) << '\n';
  ++cells_.stats.empty;
  cells_.stats.empty_splits += splits;
}

}  // namespace psp
