#!/usr/bin/python3
"""Plots of psp_bench --out DIR: time against n for the three arithmetic
modes (modes.csv) and the float build's error against the perturbation size
(perturbation.csv). Debian's python3-matplotlib; writes PNGs into DIR."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(out):
    written = []
    modes = os.path.join(out, "modes.csv")
    if os.path.exists(modes):
        r = rows(modes)
        n = [int(x["n"]) for x in r]
        fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
        for key, label in (("exact_s", "exact (GMP only)"), ("filtered_s", "filtered (exact)"), ("double_s", "double")):
            a.semilogy(n, [max(float(x[key]), 1e-6) for x in r], marker="o", label=label)
        a.set_xlabel("n (triangles)")
        a.set_ylabel("median build time (s)")
        a.set_title("Build time by arithmetic")
        a.grid(True, which="both", alpha=0.3)
        a.legend()
        for key, label in (("filtered_over_double", "filtered / double"), ("exact_over_double", "exact / double"),
                           ("exact_over_filtered", "exact / filtered")):
            b.plot(n, [float(x[key]) for x in r], marker="o", label=label)
        b.axhline(2, color="gray", ls="--", lw=1, label="goal: filtered within 2x of double")
        b.set_xlabel("n (triangles)")
        b.set_ylabel("time ratio")
        b.set_title("Ratios in one run")
        b.grid(True, alpha=0.3)
        b.legend()
        fig.tight_layout()
        path = os.path.join(out, "time_vs_n.png")
        fig.savefig(path, dpi=120)
        written.append(path)
    pert = os.path.join(out, "perturbation.csv")
    if os.path.exists(pert):
        r = rows(pert)
        fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
        for tol in sorted({x["tolerance"] for x in r}, key=float):
            sub = [x for x in r if x["tolerance"] == tol]
            k = [int(x["k"]) for x in sub]
            a.plot(k, [100 * float(x["decision_error"]) for x in sub], marker="o", label="eps = " + tol)
            b.plot(k, [100 * float(x["tree_error"]) for x in sub], marker="o", label="eps = " + tol)
        for ax, what in ((a, "decisions not reproduced (%)"), (b, "trees that differ (%)")):
            ax.set_xlabel("perturbation 2^-k of a degenerate scene: k")
            ax.set_ylabel(what)
            ax.grid(True, alpha=0.3)
            ax.legend()
        a.set_title("Float build: decision error")
        b.set_title("Float build: wrong trees (the exact build is always right)")
        fig.tight_layout()
        path = os.path.join(out, "error_vs_perturbation.png")
        fig.savefig(path, dpi=120)
        written.append(path)
    for p in written:
        print("wrote", p)
    return 0 if written else 2


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: plot_bench.py DIR", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
