#!/usr/bin/python3
"""Write fake summary.csv / fits.csv into DIR, for exercising plot_experiment.py.

Usage: /usr/bin/python3 scripts/sample_experiment_data.py DIR [--no-v] [--empty-v]
                                                          [--n-max N] [--no-std]

  --no-v     omit the optional v_* / cgv_* columns and the V / CGV fit rows
  --empty-v  keep the v_* / cgv_* columns but leave their values empty
  --n-max N  largest n (default 10; use 1 to test the single-n case)
  --no-std   omit the <metric>_std columns

The numbers are NOT experimental results: untrimmed size grows like 0.3 n^5,
CG-trimmed like 0.3 n^4.3, with a little deterministic noise.
"""
import argparse
import math
import os
import random

COLUMNS = ["n", "scenes", "leaves", "transparent_leaves", "nontransparent_leaves",
           "height", "build_seconds", "nodes", "c_nodes", "g_nodes", "cg_nodes",
           "v_nodes", "cgv_nodes", "c_leaves", "g_leaves", "cg_leaves", "v_leaves",
           "cgv_leaves"]
STD_COLUMNS = ["leaves_std", "height_std", "build_seconds_std", "nodes_std", "cg_nodes_std"]
PAPER = {"none": (0.315, 5.17), "CG": (0.879, 4.31)}


def fit(ns, ys):
    """Least squares of ln(y) against ln(n); returns (a, c) with y ~ a n^c."""
    xs = [math.log(n) for n in ns]
    ls = [math.log(y) for y in ys]
    mx, my = sum(xs) / len(xs), sum(ls) / len(ls)
    sxx = sum((x - mx) ** 2 for x in xs)
    c = sum((x - mx) * (l - my) for x, l in zip(xs, ls)) / sxx
    return math.exp(my - c * mx), c


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--no-v", action="store_true")
    ap.add_argument("--empty-v", action="store_true")
    ap.add_argument("--n-max", type=int, default=10)
    ap.add_argument("--no-std", action="store_true")
    args = ap.parse_args()
    os.makedirs(args.dir, exist_ok=True)
    rng = random.Random(1234)
    noise = lambda: math.exp(rng.gauss(0.0, 0.08))

    cols = [c for c in COLUMNS if not (args.no_v and c.startswith(("v_", "cgv_")))]
    if not args.no_std:
        cols += STD_COLUMNS
    rows = []
    for n in range(1, args.n_max + 1):
        nodes = max(3.0, 0.3 * n ** 5 * noise())
        cg = max(1.0, nodes * n ** -0.7 * noise())  # ~0.3 n^4.3
        leaves = (nodes + 1) / 2
        trans = leaves * (0.6 + 0.02 * n)
        r = {"n": n, "scenes": 100, "leaves": leaves, "transparent_leaves": trans,
             "nontransparent_leaves": leaves - trans, "height": 2.5 * n + 0.1 * n * n,
             "build_seconds": 2e-6 * n ** 5.3 * noise(), "nodes": nodes,
             "c_nodes": nodes * 0.8 * n ** -0.1, "g_nodes": nodes * 0.7 * n ** -0.3,
             "cg_nodes": cg, "v_nodes": nodes * 0.6 * n ** -0.4,
             "cgv_nodes": max(1.0, cg * 0.8 * n ** -0.3)}
        for k in ("c", "g", "cg", "v", "cgv"):
            r[k + "_leaves"] = (r[k + "_nodes"] + 1) / 2
        for k in STD_COLUMNS:
            r[k] = 0.15 * r[k[:-4]]
        if args.empty_v:
            for k in r:
                if k.startswith(("v_", "cgv_")):
                    r[k] = ""
        rows.append(r)

    fmt = lambda v: v if isinstance(v, str) else str(v) if isinstance(v, int) else "%.6g" % v
    with open(os.path.join(args.dir, "summary.csv"), "w") as f:
        f.write(",".join(cols) + "\n")
        for r in rows:
            f.write(",".join(fmt(r[c]) for c in cols) + "\n")

    # Fit over n = 3..n_max (the paper drops the two leftmost points).
    used = [r for r in rows if r["n"] >= 3]
    trims = [("none", "nodes"), ("C", "c_nodes"), ("G", "g_nodes"), ("CG", "cg_nodes")]
    if not (args.no_v or args.empty_v):
        trims += [("V", "v_nodes"), ("CGV", "cgv_nodes")]
    with open(os.path.join(args.dir, "fits.csv"), "w") as f:
        f.write("trim,a,c,n_from,n_to,paper_a,paper_c\n")
        if len(used) >= 2:
            for trim, col in trims:
                a, c = fit([r["n"] for r in used], [r[col] for r in used])
                pa, pc = PAPER.get(trim, ("", ""))
                f.write("%s,%.6g,%.6g,%d,%d,%s,%s\n"
                        % (trim, a, c, used[0]["n"], used[-1]["n"], pa, pc))
    print("wrote %s/summary.csv and %s/fits.csv" % (args.dir, args.dir))


if __name__ == "__main__":
    main()
