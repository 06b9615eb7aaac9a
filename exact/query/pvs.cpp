#include "exact/query/pvs.hpp"

#include <atomic>
#include <chrono>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace psp {

namespace {

std::vector<int> shard_objects(size_t objects, const PvsOptions& o) {
  if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
    throw std::invalid_argument("pvs: shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) +
                                ": want 0 <= i < N");
  std::vector<int> out;
  for (size_t k = static_cast<size_t>(o.shard); k < objects; k += static_cast<size_t>(o.shards))
    out.push_back(static_cast<int>(k));
  return out;
}

// Answers entry i of `entries` with `answer_one(i)` on `jobs` threads.
template <class Answer>
void answer_all(std::vector<PvsEntry>& entries, int jobs, const PvsProgress& progress,
                const std::function<void(PvsEntry&)>& answered, const Answer& answer_one) {
  std::atomic<size_t> next{0};
  std::mutex lock;
  size_t done = 0;
  std::exception_ptr failure;
  auto work = [&] {
    for (size_t i; (i = next++) < entries.size();) {
      try {
        answer_one(entries[i]);
        if (answered) answered(entries[i]);
      } catch (...) {
        std::lock_guard<std::mutex> g(lock);
        if (!failure) failure = std::current_exception();
        next = entries.size();
        return;
      }
      std::lock_guard<std::mutex> g(lock);
      ++done;
      if (progress) progress(done, entries.size());
    }
  };
  const int n = std::max(1, std::min(jobs, static_cast<int>(entries.size())));
  std::vector<std::thread> threads;
  for (int t = 1; t < n; ++t) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

PvsResult finish(std::vector<PvsEntry> entries, std::chrono::steady_clock::time_point start) {
  PvsResult r;
  r.entries = std::move(entries);
  for (const auto& e : r.entries) (e.answer.visible ? r.visible : r.hidden) += 1;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::vector<PvsEntry> entries_of(const std::vector<std::vector<int>>& objects, const PvsOptions& options) {
  std::vector<PvsEntry> entries;
  for (const int k : shard_objects(objects.size(), options)) {
    PvsEntry e;
    e.object = k;
    e.faces = objects[static_cast<size_t>(k)];
    if (e.faces.empty()) throw std::invalid_argument("pvs: object " + std::to_string(k) + " has no face");
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace

std::vector<std::vector<int>> scene_objects(const Scene& scene) {
  std::vector<std::vector<int>> out(object_count(scene));
  for (size_t k = 0; k < scene.polygons.size(); ++k) {
    const int o = object_of(scene, k);
    if (o < 0) continue;
    if (static_cast<size_t>(o) >= out.size()) out.resize(static_cast<size_t>(o) + 1);
    out[static_cast<size_t>(o)].push_back(static_cast<int>(k));
  }
  return out;
}

PvsResult pvs(const Scene& scene, const Source& source, const std::vector<std::vector<int>>& objects,
              const PvsOptions& options, const PvsProgress& progress) {
  return pvs(std::make_shared<const SceneGeometry>(scene), source, objects, options, progress);
}

PvsResult pvs(const Scene& scene, const ViewCell& cell, const std::vector<std::vector<int>>& objects,
              const PvsOptions& options, const PvsProgress& progress) {
  return pvs(std::make_shared<const SceneGeometry>(scene), cell, objects, options, progress);
}

PvsResult pvs(std::shared_ptr<const SceneGeometry> geometry, const Source& source,
              const std::vector<std::vector<int>>& objects, const PvsOptions& options,
              const PvsProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<PvsEntry> entries = entries_of(objects, options);
  const VisibilityQuery query(std::move(geometry), source, options.visible);
  answer_all(entries, options.jobs, progress, options.answered, [&](PvsEntry& e) { e.answer = query.answer(e.faces); });
  return finish(std::move(entries), start);
}

PvsResult pvs(std::shared_ptr<const SceneGeometry> geometry, const ViewCell& cell,
              const std::vector<std::vector<int>>& objects, const PvsOptions& options,
              const PvsProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<PvsEntry> entries = entries_of(objects, options);
  std::deque<VisibilityQuery> faces;  // not copied: its lazy parts are made once
  for (const auto& f : view_cell_faces(cell)) faces.emplace_back(geometry, make_source(f), options.visible);
  answer_all(entries, options.jobs, progress, options.answered, [&](PvsEntry& e) {
    VisibleStats total;
    long uncertified = 0;
    for (size_t i = 0; i < faces.size(); ++i) {
      VisibleAnswer a = faces[i].answer(e.faces);
      accumulate(total, a.stats);
      if (a.visible) {
        e.answer = std::move(a);
        e.source_face = static_cast<int>(i);
        e.face_answers.clear();  // the witness alone proves it
        break;
      }
      uncertified += a.uncertified;
      if (options.visible.certify) e.face_answers.push_back(std::move(a));  // a HIDDEN cell's proof is all six
    }
    if (e.source_face < 0) e.answer.uncertified = uncertified;
    e.answer.stats = total;
  });
  return finish(std::move(entries), start);
}

}  // namespace psp
