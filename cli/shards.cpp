#include "cli/shards.hpp"

#include "cli/args.hpp"
#include "exact/core/atomic_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <dirent.h>
#include <fstream>
#include <sstream>

namespace psp::cli {

namespace {

std::map<std::string, std::string> key_values(const std::string& text) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const size_t sp = line.find(' ');
    kv[line.substr(0, sp)] = sp == std::string::npos ? "" : line.substr(sp + 1);
  }
  return kv;
}

const char* const kOwnKeys[] = {"kind", "shard", "data", "entries"};

std::string place(const ShardManifest& m) {
  return "shard " + std::to_string(m.shard) + "/" + std::to_string(m.shards) + " in " + m.dir;
}

}  // namespace

std::map<std::string, std::string> identity_map(const std::string& identity) {
  auto kv = key_values(identity);
  for (const char* k : kOwnKeys) kv.erase(k);
  return kv;
}

std::string shard_stem(const std::string& base, int shard, int shards) {
  if (shards == 1) return base;
  return base + ".shard-" + std::to_string(shard) + "-of-" + std::to_string(shards);
}

std::string manifest_text(const std::string& kind, int shard, int shards, const std::string& data, long entries,
                          const std::string& identity) {
  std::string text = "# psp " + kind + ": a complete shard (written after its data file; psp " + kind +
                     " --merge checks that every shard of the set is here)\n";
  text += "kind " + kind + "\nshard " + std::to_string(shard) + "/" + std::to_string(shards) + "\ndata " + data +
          "\nentries " + std::to_string(entries) + "\n";
  for (const auto& [k, v] : key_values(identity)) text += k + " " + v + "\n";
  return text;
}

bool read_manifest(const std::string& path, const std::string& kind, ShardManifest& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto kv = key_values(text);
  if (kv["kind"] != kind) return false;
  int i = 0, n = 0;
  char slash = 0;
  std::istringstream s(kv["shard"]);
  if (!(s >> i >> slash >> n) || slash != '/' || i < 1 || i > n) return false;
  out.path = path;
  out.dir = path.substr(0, path.rfind('/'));
  out.shard = i;
  out.shards = n;
  out.data = kv["data"];
  try {
    out.entries = std::stol(kv["entries"]);
  } catch (const std::exception&) {
    return false;
  }
  for (const char* k : kOwnKeys) kv.erase(k);
  out.identity = kv;
  return !out.data.empty();
}

std::vector<ShardManifest> find_manifests(const std::vector<std::string>& dirs, const std::string& base,
                                          const std::string& kind) {
  std::vector<ShardManifest> out;
  for (const auto& dir : dirs) {
    std::vector<std::string> names;
    if (DIR* d = ::opendir(dir.c_str())) {
      while (dirent* e = ::readdir(d)) {
        const std::string name = e->d_name;
        if (name.rfind(base, 0) == 0 && name.size() > 5 && name.compare(name.size() - 5, 5, ".done") == 0)
          names.push_back(name);
      }
      ::closedir(d);
    } else {
      throw UsageError("psp " + kind + ": cannot read the directory " + dir);
    }
    std::sort(names.begin(), names.end());
    for (const auto& name : names) {
      ShardManifest m;
      if (read_manifest(dir + "/" + name, kind, m)) out.push_back(std::move(m));
    }
  }
  return out;
}

std::string first_difference(const std::map<std::string, std::string>& a,
                             const std::map<std::string, std::string>& b) {
  std::set<std::string> keys;
  for (const auto& [k, v] : a) keys.insert(k);
  for (const auto& [k, v] : b) keys.insert(k);
  for (const auto& k : keys) {
    const auto i = a.find(k), j = b.find(k);
    if ((i == a.end()) != (j == b.end()) || (i != a.end() && i->second != j->second)) return k;
  }
  return "";
}

std::string missing_shards(const std::set<int>& have, int shards) {
  std::vector<std::pair<int, int>> runs;
  for (int i = 1; i <= shards; ++i) {
    if (have.count(i)) continue;
    if (!runs.empty() && runs.back().second == i - 1) runs.back().second = i;
    else runs.emplace_back(i, i);
  }
  const bool one = runs.size() == 1 && runs[0].first == runs[0].second;
  std::string text;
  for (const auto& [a, b] : runs) {
    if (!text.empty()) text += ",";
    text += std::to_string(a);
    if (b > a) text += "-" + std::to_string(b);
  }
  return one ? text + "/" + std::to_string(shards) : text + " of " + std::to_string(shards);
}

std::vector<ShardManifest> complete_set(const std::vector<ShardManifest>& found, const std::string& command,
                                        const std::string& hint) {
  const std::string me = "psp " + command + " --merge: ";
  if (found.empty()) throw UsageError(me + "no complete shard here (" + hint + ")");
  const ShardManifest& first = found.front();
  std::map<int, ShardManifest> by_index;
  for (const auto& m : found) {
    if (m.shards != first.shards)
      throw UsageError(me + "shards of different sets: " + place(first) + ", " + place(m));
    const std::string k = first_difference(first.identity, m.identity);
    if (!k.empty()) {
      auto value = [&](const ShardManifest& x) {
        auto it = x.identity.find(k);
        return it == x.identity.end() ? std::string("(none)") : it->second;
      };
      throw UsageError(me + "shards built with other parameters or versions (" + k + " " + value(first) + " in " +
                       place(first) + ", " + value(m) + " in " + place(m) + ")");
    }
    by_index.emplace(m.shard, m);
  }
  if (static_cast<int>(by_index.size()) != first.shards) {
    std::set<int> have;
    for (const auto& [i, m] : by_index) have.insert(i);
    const std::string missing = missing_shards(have, first.shards);
    throw UsageError(me + "missing shard" + (missing.find(" of ") == std::string::npos ? " " : "s ") + missing +
                     " (not run, or not finished; " + hint + ")");
  }
  std::vector<ShardManifest> out;
  for (auto& [i, m] : by_index) out.push_back(m);
  return out;
}

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace psp::cli
