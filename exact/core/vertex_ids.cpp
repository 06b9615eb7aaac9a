#include "exact/core/vertex_ids.hpp"

#include <unordered_map>

namespace psp {

namespace {

void mix(std::size_t& h, std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); }

void mix(std::size_t& h, const mpz_t z) {
  mix(h, static_cast<std::size_t>(mpz_sgn(z) + 1));
  for (std::size_t i = 0, n = mpz_size(z); i < n; ++i) mix(h, static_cast<std::size_t>(mpz_getlimbn(z, static_cast<mp_size_t>(i))));
}

void mix(std::size_t& h, const Rat& r) {
  mix(h, r.get_num_mpz_t());
  mix(h, r.get_den_mpz_t());
}

// Points by address, compared and hashed by value: the map copies no number.
struct ByValueHash {
  std::size_t operator()(const Point3* p) const { return ExactPointHash{}(*p); }
};
struct ByValueEqual {
  bool operator()(const Point3* a, const Point3* b) const { return *a == *b; }
};
using Numbering = std::unordered_map<const Point3*, std::uint32_t, ByValueHash, ByValueEqual>;

std::uint32_t number(Numbering& seen, const Point3& p) {
  return seen.emplace(&p, static_cast<std::uint32_t>(seen.size())).first->second;
}

}  // namespace

std::size_t ExactPointHash::operator()(const Point3& p) const {
  std::size_t h = 0;
  mix(h, p.x);
  mix(h, p.y);
  mix(h, p.z);
  return h;
}

std::vector<std::uint32_t> distinct_vertex_ids(const PolygonVertices::Table& table, std::uint32_t* count) {
  Numbering seen;
  seen.reserve(table.size());
  std::vector<std::uint32_t> ids;
  ids.reserve(table.size());
  for (const Point3& p : table) ids.push_back(number(seen, p));
  if (count) *count = static_cast<std::uint32_t>(seen.size());
  return ids;
}

SceneVertexIds::SceneVertexIds(const Scene& scene) {
  Numbering seen;
  // Per shared table: the number of each entry once it is met (UINT32_MAX before).
  std::unordered_map<const PolygonVertices::Table*, std::vector<std::uint32_t>> tables;
  first_.reserve(scene.polygons.size() + 1);
  for (const Polygon& polygon : scene.polygons) {
    const PolygonVertices& v = polygon.vertices;
    first_.push_back(ids_.size());
    if (const PolygonVertices::Table* t = v.table()) {
      auto& cache = tables[t];
      if (cache.empty()) cache.assign(t->size(), UINT32_MAX);
      for (std::uint32_t i : v.indices()) {
        if (cache[i] == UINT32_MAX) cache[i] = number(seen, (*t)[i]);
        ids_.push_back(cache[i]);
      }
    } else {
      for (std::size_t i = 0; i < v.size(); ++i) ids_.push_back(number(seen, v[i]));
    }
  }
  first_.push_back(ids_.size());
  count_ = static_cast<std::uint32_t>(seen.size());
}

}  // namespace psp
