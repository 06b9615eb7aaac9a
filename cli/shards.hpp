// A set of shards (`--shard i/N`) and their merge: one rule for `psp
// experiment` and `psp pvs`.
//
// A shard writes its data file atomically, then its manifest DIR/STEM.done
// ("key value" lines, also atomically): the shard index, the data file, how
// many entries it holds, and its identity — the psp version and every
// parameter that changes an entry. A merge takes the manifests of the
// directories it is given and refuses (UsageError, exit 2) unless they form
// one complete set: the same identity and N, and every shard 1..N present.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace psp::cli {

// "BASE" for an unsharded run (1/1), else "BASE.shard-i-of-N".
std::string shard_stem(const std::string& base, int shard, int shards);

struct ShardManifest {
  std::string dir, path;   // where it was found
  int shard = 1, shards = 1;
  std::string data;        // the data file's name, in dir
  long entries = 0;
  std::map<std::string, std::string> identity;  // version and parameters
};

// The manifest's text; `identity` are "key value" lines (comments dropped).
std::string manifest_text(const std::string& kind, int shard, int shards, const std::string& data, long entries,
                          const std::string& identity);

// The identity lines as a manifest holds them (comments dropped).
std::map<std::string, std::string> identity_map(const std::string& identity);

// DIR/STEM.done parsed, or false when it is absent or not a `kind` manifest.
bool read_manifest(const std::string& path, const std::string& kind, ShardManifest& out);

// Every `kind` manifest BASE*.done in the directories.
std::vector<ShardManifest> find_manifests(const std::vector<std::string>& dirs, const std::string& base,
                                          const std::string& kind);

// One manifest per shard 1..N, in order. Throws UsageError (`command` names
// the caller) when there is none, when two differ in N or in identity (the
// key, both values and both places), or when shards are missing ("missing
// shard 3/3", "missing shards 2-4,7 of 10"). A shard found twice with the
// same identity counts once (the first).
std::vector<ShardManifest> complete_set(const std::vector<ShardManifest>& found, const std::string& command,
                                        const std::string& hint);

// "3/3", "2-4,7 of 10": the shards of 1..N not in `have`, for messages.
std::string missing_shards(const std::set<int>& have, int shards);

// The first key whose values differ ("" when none), for identity maps.
std::string first_difference(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b);

// 64-bit FNV-1a as 16 hex digits (a scene's identity in a manifest).
std::string fnv1a_hex(const std::string& text);

}  // namespace psp::cli
