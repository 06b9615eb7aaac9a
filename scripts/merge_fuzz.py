#!/usr/bin/env python3
"""Merges the summaries of one sharded `psp fuzz` campaign.

    merge_fuzz.py OUT N

reads OUT/summary.shard-i-of-N.json for i = 1..N (`psp fuzz --shard i/N
--summary-json ...`, as scripts/slurm/fuzz.sbatch and the GNU parallel recipe
write them) and writes OUT/summary.json (the schema of psp fuzz --json, with
"shard": null) at once. Exit 2 when a shard is missing (naming them) or when
shards differ in version, seed, size, eps, certify or families; exit 1 when a
shard found an exact-build failure (listed); 0 otherwise.
"""
import json
import os
import sys

SAME = ("version", "command", "seed", "size", "eps", "certify")
FAMILY_COUNTS = ("scenes", "float_trees_differ", "float_trims_differ", "float_errors", "decisions",
                 "wrong_decisions", "visibility_checked", "exact_failures")


def missing_text(have, n):
    runs = []
    for i in range(1, n + 1):
        if i in have:
            continue
        if runs and runs[-1][1] == i - 1:
            runs[-1][1] = i
        else:
            runs.append([i, i])
    text = ",".join(str(a) if a == b else f"{a}-{b}" for a, b in runs)
    return f"shard {text}/{n}" if len(runs) == 1 and runs[0][0] == runs[0][1] else f"shards {text} of {n}"


def fail(message):
    print(f"merge_fuzz: {message}", file=sys.stderr)
    sys.exit(2)


def main():
    if len(sys.argv) != 3 or not sys.argv[2].isdigit() or int(sys.argv[2]) < 1:
        fail("usage: merge_fuzz.py OUT N")
    out, n = sys.argv[1], int(sys.argv[2])
    shards = {}
    for i in range(1, n + 1):
        path = os.path.join(out, f"summary.shard-{i}-of-{n}.json")
        try:
            with open(path, encoding="utf-8") as f:
                shards[i] = (path, json.load(f))
        except FileNotFoundError:
            continue
        except (OSError, ValueError) as e:
            fail(f"{path}: not a psp fuzz summary ({e})")
    if len(shards) != n:
        fail(f"missing {missing_text(set(shards), n)} in {out} (not run, or not finished)")
    first_path, first = shards[1]
    for i, (path, s) in shards.items():
        if s.get("shard") != f"{i}/{n}":
            fail(f"{path} says shard {s.get('shard')}, not {i}/{n}")
        for key in SAME:
            if s.get(key) != first.get(key):
                fail(f"shards of other versions or options: {key} {first.get(key)!r} in {first_path}, "
                     f"{s.get(key)!r} in {path}")
        if [f["family"] for f in s["families"]] != [f["family"] for f in first["families"]]:
            fail(f"shards of other --family lists: {first_path}, {path}")
    merged = {k: first[k] for k in SAME}
    merged["shard"] = None
    merged["seconds"] = max(s["seconds"] or 0 for _, s in shards.values())
    for key in ("scenes", "float_findings", "bugs"):
        merged[key] = sum(s[key] for _, s in shards.values())
    merged["findings_dir"] = out
    families = []
    for k, fam in enumerate(first["families"]):
        f = {"family": fam["family"]}
        for key in FAMILY_COUNTS:
            f[key] = sum(s["families"][k][key] for _, s in shards.values())
        degenerate = {}
        for _, s in shards.values():
            for kind, count in s["families"][k]["degenerate"].items():
                degenerate[kind] = degenerate.get(kind, 0) + count
        f["degenerate"] = degenerate
        families.append(f)
    merged["families"] = families
    merged["exact_failures"] = [x for _, s in shards.values() for x in s["exact_failures"]]
    target = os.path.join(out, "summary.json")
    tmp = f"{target}.tmp.{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(merged, f, indent=None)
        f.write("\n")
    os.replace(tmp, target)
    print(f"merge_fuzz: {n} shards, {merged['scenes']} scenes, {merged['float_findings']} float findings, "
          f"{merged['bugs']} exact-build failures -> {target}")
    for x in merged["exact_failures"]:
        print(f"  EXACT BUILD FAILURE {x['family']} seed {x['seed']}: {x['failure']}", file=sys.stderr)
    sys.exit(1 if merged["bugs"] else 0)


if __name__ == "__main__":
    main()
