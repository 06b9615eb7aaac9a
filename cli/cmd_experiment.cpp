// psp experiment [--max-n 14] [--scenes 100] [--out DIR] [--jobs J] [--shard i/N]
// psp experiment --merge [SHARD_DIR ...] --out DIR
//
// The paper's Section 4 experiment: SPEC §7's scenes with seeds 1..scenes for
// each n, every trim, one CSV row per scene appended as it finishes (an
// interrupted run resumes), then per-n means, fits and plots.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/json.hpp"
#include "cli/progress.hpp"
#include "cli/shards.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/cpus.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/tools/experiment.hpp"

#include <algorithm>
#include <map>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <dirent.h>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <set>
#include <sys/file.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <vector>

#ifndef PSP_SOURCE_DIR
#define PSP_SOURCE_DIR "."
#endif

namespace psp::cli {

namespace {

void make_dir(const std::string& dir) { make_directories(dir); }

// scenes*.csv and scenes*.csv.partial: every file that may hold rows.
std::vector<std::string> csv_files_in(const std::string& dir) {
  std::vector<std::string> out;
  auto ends = [](const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      if (name.rfind("scenes", 0) == 0 && (ends(name, ".csv") || ends(name, ".csv.partial")))
        out.push_back(dir + "/" + name);
    }
    ::closedir(d);
  }
  return out;
}

// --out belongs to one writer of each file at a time: two runs appending to
// the same rows would interleave them. Non-blocking flocks (released when the
// process ends, however it ends): an unsharded run and a merge hold
// DIR/experiment.lock exclusively; a shard holds it shared (shards of a set
// run side by side in one DIR, e.g. Slurm array tasks on a shared file
// system) and its own DIR/scenes.shard-i-of-N.lock exclusively. A lock file
// holds its exclusive holder's pid for the second run's message.
class DirectoryLock {
 public:
  DirectoryLock(const std::string& dir, const std::string& shard_name) {
    const std::string path = dir + "/experiment.lock";
    fd_ = open_lock(path);
    if (shard_name.empty()) {
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const bool shards = ::flock(fd_, LOCK_SH | LOCK_NB) == 0;  // held shared: by shards
        const std::string who = shards ? "psp experiment shards" : "another psp experiment (pid " + pid_in(fd_) + ")";
        ::close(fd_);
        throw UsageError("psp experiment: " + dir + " is in use by " + who);
      }
      write_pid(fd_);
      return;
    }
    if (::flock(fd_, LOCK_SH | LOCK_NB) != 0) {
      const std::string who = pid_in(fd_);
      ::close(fd_);
      throw UsageError("psp experiment: " + dir + " is in use by another psp experiment (pid " + who + ")");
    }
    const std::string own = dir + "/" + shard_name + ".lock";
    shard_fd_ = open_lock(own);
    if (::flock(shard_fd_, LOCK_EX | LOCK_NB) != 0) {
      const std::string who = pid_in(shard_fd_);
      ::close(shard_fd_);
      ::close(fd_);
      throw UsageError("psp experiment: " + shard_name + " in " + dir + " is in use by another psp experiment (pid " +
                       who + ")");
    }
    write_pid(shard_fd_);
  }
  ~DirectoryLock() {
    if (shard_fd_ >= 0) ::close(shard_fd_);
    ::close(fd_);
  }
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  static int open_lock(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) throw std::runtime_error(path + ": cannot create the lock file");
    return fd;
  }
  static std::string pid_in(int fd) {
    char pid[32] = {0};
    const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
    std::string who = n > 0 ? std::string(pid, static_cast<size_t>(n)) : "unknown";
    while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
    return who;
  }
  static void write_pid(int fd) {
    const std::string me = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) < 0) {
      // the lock holds anyway; only the message of a second run loses the pid
    }
  }
  int fd_ = -1, shard_fd_ = -1;
};

// Held while params.txt is checked or written: shards of a set starting
// together in one DIR must not each find it missing and write their own.
class ParamsLock {
 public:
  explicit ParamsLock(const std::string& dir) {
    const std::string path = dir + "/params.lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot create the lock file");
    while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~ParamsLock() { ::close(fd_); }
  ParamsLock(const ParamsLock&) = delete;
  ParamsLock& operator=(const ParamsLock&) = delete;

 private:
  int fd_ = -1;
};

std::string read_text(const std::string& path, bool& exists) {
  std::ifstream in(path, std::ios::binary);
  exists = static_cast<bool>(in);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool has_rows(const std::string& dir) {
  for (const auto& file : csv_files_in(dir))
    if (!read_rows(file).empty()) return true;
  return false;
}

// The rows in `dir` were built with the parameters `want`, or there are none
// yet (then params.txt is written). Refuses (exit 2) otherwise: resuming with
// another --size would silently mix two experiments in one table.
void check_params(const std::string& dir, const std::string& want) {
  const ParamsLock lock(dir);
  bool exists = false;
  const std::string have = read_text(dir + "/params.txt", exists);
  if (exists) {
    const ParamsDifference d = params_difference(have, want);
    if (!d.key.empty())
      throw UsageError("psp experiment: the rows in " + dir + " were built with other parameters (" + d.key +
                       " " + d.first + ", this run: " + d.second + "); use another --out, or the same options");
    return;
  }
  if (has_rows(dir))
    throw UsageError("psp experiment: " + dir + " has scene rows but no params.txt (written by an older psp), "
                     "so which --size built them is unknown; use another --out, or add the params.txt of a "
                     "run with the same options");
  write_file_atomically(dir + "/params.txt", want);
}

// What every shard of a set shares (its manifest's identity): the scene
// list's parameters and params.txt (every parameter that changes a row, and
// the psp version).
std::string shard_identity(int min_n, int max_n, int scenes, const std::string& params) {
  return "min_n " + std::to_string(min_n) + "\nmax_n " +
         std::to_string(max_n) + "\nscenes_per_n " + std::to_string(scenes) + "\n" + params;
}

int identity_int(const ShardManifest& m, const std::string& key) {
  auto it = m.identity.find(key);
  try {
    if (it != m.identity.end()) return std::stoi(it->second);
  } catch (const std::exception&) {
  }
  throw UsageError("psp experiment --merge: " + m.path + " has no valid '" + key + "' line");
}

std::string scene_name(const std::pair<int, std::uint64_t>& s) {
  return "n=" + std::to_string(s.first) + " seed=" + std::to_string(s.second);
}

// --merge: the rows of one complete set of shards (every shard 1..N of the
// same parameters and version, each shard's file holding each of its scenes),
// sorted by (n, seed). Exit 2 otherwise, naming what is missing.
std::vector<SceneRow> gather(const std::vector<std::string>& dirs) {
  const auto set = complete_set(find_manifests(dirs, "scenes", "experiment"), "experiment",
                                "each shard writes DIR/scenes.shard-i-of-N.done when all its scenes are built; "
                                "rerun the missing ones, they resume");
  std::vector<SceneRow> rows;
  for (const auto& m : set) {
    const int min_n = identity_int(m, "min_n"), max_n = identity_int(m, "max_n"), scenes = identity_int(m, "scenes_per_n");
    std::map<std::pair<int, std::uint64_t>, SceneRow> have;
    for (auto& r : read_rows(m.dir + "/" + m.data)) have.emplace(std::pair{r.n, r.seed}, std::move(r));
    const auto want = shard_scenes(min_n, max_n, scenes, m.shard, m.shards);
    long missing = 0;
    std::string first;
    for (const auto& s : want) {
      auto it = have.find(s);
      if (it == have.end()) {
        if (!missing++) first = scene_name(s);
      } else {
        rows.push_back(std::move(it->second));
      }
    }
    if (missing)
      throw UsageError("psp experiment --merge: shard " + std::to_string(m.shard) + "/" + std::to_string(m.shards) +
                       " in " + m.dir + " is incomplete: " + m.data + " lacks " + std::to_string(missing) + " of its " +
                       std::to_string(want.size()) + " scenes (first " + first + "); rerun that shard");
  }
  std::sort(rows.begin(), rows.end(),
            [](const SceneRow& a, const SceneRow& b) { return std::pair{a.n, a.seed} < std::pair{b.n, b.seed}; });
  return rows;
}

std::string rows_text(std::vector<SceneRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const SceneRow& a, const SceneRow& b) { return std::pair{a.n, a.seed} < std::pair{b.n, b.seed}; });
  std::string text = csv_header() + "\n";
  for (const auto& r : rows) text += csv_line(r) + "\n";
  return text;
}

// --merge: every directory's rows must come from the same parameters; they
// become out's params.txt.
void check_merge_params(const std::vector<std::string>& dirs, const std::string& out) {
  std::string reference, from;
  for (const auto& dir : dirs) {
    bool exists = false;
    const std::string text = read_text(dir + "/params.txt", exists);
    if (!exists) {
      if (has_rows(dir))
        throw UsageError("psp experiment: " + dir + " has scene rows but no params.txt (written by an older "
                         "psp); cannot tell whether they match the others");
      continue;
    }
    if (from.empty()) {
      reference = text;
      from = dir;
      continue;
    }
    const ParamsDifference d = params_difference(reference, text);
    if (!d.key.empty())
      throw UsageError("psp experiment: cannot merge rows built with other parameters (" + d.key + " " +
                       d.first + " in " + from + ", " + d.second + " in " + dir + ")");
  }
  if (!from.empty() && from != out) write_file_atomically(out + "/params.txt", reference);
}

// Writes the summary, fits and plots; returns whether the plots were made.
// `human`: print the table (not under --json, whose stdout is JSON only).
bool finish(const std::string& out, const std::vector<SceneRow>& rows, bool plots, bool human) {
  const std::string table = write_summary(out, rows);
  if (human)
    std::cout << "\n" << table << "\nwrote " << out << "/summary.csv, " << out << "/fits.csv, "
              << out << "/fits.md\n";
  if (!plots) return false;
  const std::string script = std::string(PSP_SOURCE_DIR) + "/scripts/plot_experiment.py";
  // The plotter's own output goes to stderr: stdout may be JSON.
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out + "' 1>&2";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "psp experiment: plotting failed (needs Debian's python3-matplotlib; "
                 "run: " << cmd << ")\n";
    return false;
  }
  return true;
}

// docs/schemas/experiment.schema.json
std::string summary_json(const std::string& mode, const std::string& out, long scenes, long built,
                         const std::string& shard, bool plotted, int threads = 0, int jobs = 0) {
  JsonObject j = json_document("experiment");
  j.add("mode", mode).add("out", out).add("scenes", scenes).add("built", built);
  if (threads > 0) j.add("threads", static_cast<long>(threads)).add("jobs", static_cast<long>(jobs));
  else j.raw("threads", "null").raw("jobs", "null");
  if (shard.empty()) j.raw("shard", "null");
  else j.add("shard", shard);
  if (mode == "shard") j.raw("summary", "null").raw("fits", "null");  // the merge writes them
  else j.add("summary", out + "/summary.csv").add("fits", out + "/fits.csv");
  j.add("plots", plotted);
  return j.str();
}

}  // namespace

int cmd_experiment(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"max-n", true, "largest number of triangles (default 14)"},
      {"min-n", true, "smallest number of triangles (default 1)"},
      {"scenes", true, "scenes per n, seeds 1..K (default 100)"},
      {"size", true, "box size S (default 65536)"},
      {"out", true, "output directory (default experiment-results)"},
      {"jobs", true, "scenes built in parallel (default: the CPUs this process may use, divided by --threads)"},
      {"threads", true, "the most threads one scene's build may use (default: the CPUs); scenes and subtrees "
                        "share the CPUs, so no more threads run than there are (docs/parallel.md)"},
      {"shard", true, "i/N: run every N-th scene (for batch schedulers)"},
      {"merge", false, "join one complete set of shards from --out and the given dirs, then summarise"},
      {"no-plots", false, "skip the PNG plots"},
      {"json", false, "print one JSON object at the end (docs/schemas/experiment.schema.json)"},
      {"quiet", false, "no progress bar"},
      {"help", false, "this help"},
  };
  Args args("experiment", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp experiment [options]\n       psp experiment --merge "
                 "[SHARD_DIR ...] --out DIR\n"
              << Args::usage(specs)
              << "DIR/params.txt records what changes a row (--size, ...): a resume or a merge with\n"
                 "other parameters exits 2. DIR is locked: a second experiment into it exits 2 (shards of\n"
                 "one set may share it). Rows are appended to DIR/scenes[.shard-i-of-N].csv.partial as\n"
                 "they are built (a killed run resumes from it); when all are built, the .csv is written\n"
                 "at once, then its manifest .done. --merge exits 2 unless every shard 1..N of one set\n"
                 "(same parameters, version, --min-n/--max-n/--scenes) is complete, naming the missing.\n"
              << kExitCodesHelp;
    return kExitOk;
  }
  const bool json = args.has("json"), human = !json;
  const std::string out = args.get("out", "experiment-results");
  make_dir(out);
  const bool plots = !args.has("no-plots");
  if (args.has("merge")) {
    const DirectoryLock lock_out(out, "");  // until the process ends
    std::vector<std::string> dirs{out};
    for (const auto& d : args.positional())
      if (d != out) dirs.push_back(d);
    const auto rows = gather(dirs);
    check_merge_params(dirs, out);
    write_file_atomically(out + "/merged-scenes.csv", rows_text(rows));
    if (human) std::cout << "merged " << rows.size() << " scenes into " << out << "/merged-scenes.csv\n";
    const bool plotted = finish(out, rows, plots, human);
    if (json) std::cout << summary_json("merge", out, static_cast<long>(rows.size()), 0, "", plotted) << std::endl;
    return kExitOk;
  }
  if (!args.positional().empty())
    throw UsageError("psp experiment: unexpected argument '" + args.positional()[0] + "'");
  const int max_n = static_cast<int>(args.get_int("max-n", 14, 1, 1000));
  const int min_n = static_cast<int>(args.get_int("min-n", 1, 1, max_n));
  const int scenes = static_cast<int>(args.get_int("scenes", 100, 1, 1000000));
  const std::int64_t size = args.get_int("size", 65536, 2, std::int64_t{1} << 40);
  // Scenes and subtrees share the CPUs the run uses (docs/parallel.md):
  // each scene's thread holds a slot, and a build hands a subtree to another
  // thread only when a slot is free -- in a sweep, at its tail, when fewer
  // scenes than slots are left. The slots: jobs x threads when both are
  // given, the jobs when only --jobs is (a scheduler's allocation), else the
  // CPUs. So no more threads run than the run was given.
  const int cpus = std::min(available_cpus(), 256);
  const bool given_jobs = args.has("jobs"), given_threads = args.has("threads");
  const int threads = static_cast<int>(
      args.get_int("threads", given_jobs ? args.get_int("jobs", cpus, 1, 256) : cpus, 1, 256));
  const int jobs =
      static_cast<int>(args.get_int("jobs", given_threads ? std::max(1, cpus / threads) : cpus, 1, 256));
  const int slot_count = given_jobs ? (given_threads ? std::min(jobs * threads, 65536) : jobs) : cpus;
  CpuSlots slots(slot_count);
  const auto [shard, shards] = args.has("shard") ? parse_shard("experiment", args.get("shard")) : std::pair{1, 1};
  ExperimentParams params;
  params.size = size;
  const std::string stem = shard_stem("scenes", shard, shards);
  const DirectoryLock lock_out(out, shards == 1 ? "" : stem);  // until the process ends
  const std::string params_txt = params_text(params);
  check_params(out, params_txt);
  // The rows so far: the complete file of an earlier run and the partial one
  // of an interrupted run. New rows go to the partial file; the complete file
  // and then its manifest are written once every scene of this run is built.
  const std::string file = out + "/" + stem + ".csv", partial = file + ".partial", manifest = out + "/" + stem + ".done";
  const std::string identity = shard_identity(min_n, max_n, scenes, params_txt);
  std::vector<SceneRow> done;
  std::set<std::pair<int, std::uint64_t>> have;
  for (const auto& path : {file, partial})
    for (auto& r : read_rows(path))
      if (have.insert({r.n, r.seed}).second) done.push_back(std::move(r));
  std::vector<std::pair<int, std::uint64_t>> todo;
  for (const auto& s : shard_scenes(min_n, max_n, scenes, shard, shards))
    if (!have.count(s)) todo.push_back(s);
  // A manifest says "complete": it goes while scenes remain (and is written
  // again, with this run's parameters, when they are built).
  if (!todo.empty() && ::unlink(manifest.c_str()) != 0 && errno != ENOENT)
    throw std::runtime_error(manifest + ": cannot remove the manifest of an earlier run");
  write_file_atomically(partial, rows_text(done));  // resume: the complete rows, cleanly
  // Work estimate ~ n^5 (the paper's growth) for the progress bar's ETA.
  double total = 0;
  for (const auto& [n, s] : todo) total += std::pow(n, 5.0);
  std::cerr << "psp experiment: " << todo.size() << " scenes to build (" << done.size()
            << " already in " << file << "), up to " << threads << " threads per scene, " << slot_count
            << " running at most, " << jobs << " jobs\n";
  make_dir(out + "/disagreements");

  std::ofstream append(partial, std::ios::app);
  std::mutex lock;
  std::atomic<size_t> next{0};
  double finished = 0;
  long count = 0;
  Progress progress("experiment", !args.has("quiet"));
  std::vector<std::string> errors;
  auto worker = [&]() {
    for (;;) {
      const size_t i = next++;
      if (i >= todo.size()) return;
      const auto [n, seed] = todo[i];
      try {
        std::string off, dis;
        slots.take();
        SceneRow row;
        try {
          row = run_scene(n, seed, size, &off, &dis, threads, &slots);
        } catch (...) {
          slots.give();
          throw;
        }
        slots.give();
        std::lock_guard<std::mutex> g(lock);
        append << csv_line(row) << '\n';
        append.flush();
        done.push_back(row);
        if (!dis.empty()) {
          char name[64];
          std::snprintf(name, sizeof name, "/disagreements/n%02d-s%04llu", n,
                        static_cast<unsigned long long>(seed));
          write_file_atomically(out + name + ".off", off);
          write_file_atomically(out + name + ".jsonl", dis);
        }
        finished += std::pow(n, 5.0);
        ++count;
        progress.update(total > 0 ? finished / total : 1,
                        std::to_string(count) + "/" + std::to_string(todo.size()) +
                            " scenes, n=" + std::to_string(n));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> g(lock);
        errors.push_back("n=" + std::to_string(n) + " seed=" + std::to_string(seed) + ": " +
                         e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.finish();
  for (const auto& e : errors) std::cerr << "psp experiment: " << e << '\n';
  if (!errors.empty()) return kExitInternal;  // a scene that threw: no complete answer
  append.close();
  if (!append) throw std::runtime_error(partial + ": a write failed");
  // Complete: the rows at once, then the manifest that says so.
  write_file_atomically(file, rows_text(done));
  write_file_atomically(manifest, manifest_text("experiment", shard, shards, stem + ".csv",
                                                static_cast<long>(done.size()), identity));
  if (::unlink(partial.c_str()) != 0 && errno != ENOENT)
    throw std::runtime_error(partial + ": cannot remove it");
  if (shards > 1) {
    if (human)
      std::cout << "shard " << shard << "/" << shards << " done: " << file
                << "\nwhen all shards are done: psp experiment --merge --out " << out << "\n";
    else
      std::cout << summary_json("shard", out, static_cast<long>(done.size()), count,
                                std::to_string(shard) + "/" + std::to_string(shards), false, threads, jobs)
                << std::endl;
    return kExitOk;
  }
  const bool plotted = finish(out, done, plots, human);
  if (human) std::cout << "plots and tables are in " << out << "/\n";
  else
    std::cout << summary_json("run", out, static_cast<long>(done.size()), count, "", plotted, threads, jobs)
              << std::endl;
  return kExitOk;
}

}  // namespace psp::cli
