#!/usr/bin/python3
"""Plot the Plücker-space-partition-tree experiment (Mount & Pu, figs. 7-13).

Usage: /usr/bin/python3 scripts/plot_experiment.py DIR

Reads DIR/summary.csv (one row per n, means over scenes; optional
<metric>_std columns) and DIR/fits.csv (s(n) ~ a n^c fits per trim), writes
fig07_leaves.png ... fig13b_fit_cgv.png into DIR and prints "wrote FILE" for
each.  Columns are looked up by header name; unknown columns are ignored and
curves whose columns are absent (or entirely empty) are skipped.  Notes about
skipped plots go to stderr.  Exit status 2 if summary.csv cannot be read.
Needs Debian's python3-matplotlib (run with /usr/bin/python3).
"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")  # non-interactive: write PNGs only
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import (FixedLocator, MaxNLocator, NullLocator,  # noqa: E402
                               FuncFormatter, ScalarFormatter)

DPI = 120
TRIMS = [("No TRIM", "nodes"), ("C TRIM", "c_nodes"), ("G TRIM", "g_nodes"),
         ("CG TRIM", "cg_nodes"), ("V TRIM", "v_nodes"), ("CGV TRIM", "cgv_nodes")]


def note(msg):
    print(msg, file=sys.stderr)


def to_float(s):
    """CSV cell -> float; empty or unparseable cells become NaN (= missing)."""
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def read_csv(path):
    """Return (header, rows) with rows as dicts of stripped strings."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f, skipinitialspace=True)
        rows = [{(k or "").strip(): (v or "").strip() for k, v in r.items()} for r in reader]
        return [h.strip() for h in (reader.fieldnames or [])], rows


def read_summary(path):
    """summary.csv -> {column: float array}, rows sorted by n, NaN = missing."""
    header, rows = read_csv(path)
    if "n" not in header:
        raise ValueError("no 'n' column")
    rows = [r for r in rows if not math.isnan(to_float(r.get("n")))]
    if not rows:
        raise ValueError("no data rows")
    rows.sort(key=lambda r: to_float(r["n"]))
    return {h: np.array([to_float(r.get(h)) for r in rows]) for h in header if h}


def read_fits(path):
    """fits.csv -> {trim: {a, c, n_from, n_to, paper_a, paper_c}} (floats/NaN)."""
    _, rows = read_csv(path)
    keys = ("a", "c", "n_from", "n_to", "paper_a", "paper_c")
    return {r.get("trim", ""): {k: to_float(r.get(k)) for k in keys} for r in rows}


def has(data, col):
    return col in data and not np.all(np.isnan(data[col]))


def new_axes(title, xlabel, ylabel):
    fig, ax = plt.subplots(figsize=(7, 4.8))
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="major", alpha=0.4)
    return fig, ax


def save(fig, ax, outdir, name, written):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="best")
    fig.tight_layout()
    path = os.path.join(outdir, name)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    written.append(path)


def plain(v, _pos=None):
    """Tick label: grouped integers (12,000) for whole numbers, else %g."""
    return "{:,.0f}".format(v) if v == int(v) else "%g" % v


def short_log_y(ax, values):
    """Log y axis over less than a decade of data: label minor ticks plainly."""
    pos = values[values > 0]
    if pos.size and pos.max() < 10 * pos.min():
        ax.yaxis.set_major_formatter(FuncFormatter(plain))
        ax.yaxis.set_minor_formatter(FuncFormatter(plain))


def set_n_ticks(ax, n):
    """Integer ticks on a linear n axis: at the data's n values if few, else auto."""
    un = np.unique(n[~np.isnan(n)])
    if len(un) <= 20:
        ax.xaxis.set_major_locator(FixedLocator(un))
    else:
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    if len(un) == 1:
        ax.set_xlim(un[0] - 1, un[0] + 1)


def line_plot(data, curves, title, ylabel, outdir, name, written, log=False, counts=False):
    """Mean-vs-n plot; curves = [(label, column)].  Std band if <col>_std exists.
    counts=True labels a linear y axis with plain grouped numbers (12,000)."""
    curves = [(lab, col) for lab, col in curves if has(data, col)]
    if not curves:
        note("skip %s: none of its columns are present" % name)
        return
    n = data["n"]
    fig, ax = new_axes(title, "n (triangles)", ylabel)
    markers = "osD^vP*X"
    for i, (label, col) in enumerate(curves):
        y = data[col]
        if log:
            y = np.where(y > 0, y, np.nan)  # log axis: drop non-positive means
        (ln,) = ax.plot(n, y, marker=markers[i % len(markers)], ms=5, label=label)
        std = data.get(col + "_std")
        if std is not None and not np.all(np.isnan(std)):
            lo, hi = y - std, y + std
            if log:
                lo = np.where(lo > 0, lo, y / 10)  # keep band visible on log axis
            ax.fill_between(n, lo, hi, color=ln.get_color(), alpha=0.15, lw=0)
    set_n_ticks(ax, n)
    if log:
        ax.set_yscale("log")
        short_log_y(ax, np.concatenate([data[col] for _, col in curves]))
    else:
        ax.set_ylim(bottom=0)
        if counts:
            ax.yaxis.set_major_formatter(FuncFormatter(plain))
        else:
            ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))
    save(fig, ax, outdir, name, written)


def fit_plot(data, fits, col, trim, title, outdir, name, written):
    """Log-log plot of mean size with the least-squares fit a n^c (and the paper's)."""
    if not has(data, col):
        note("skip %s: column %s not present" % (name, col))
        return
    f = fits.get(trim)
    if f is None or math.isnan(f["a"]) or math.isnan(f["c"]):
        note("skip %s: no usable fits.csv row for trim=%s" % (name, trim))
        return
    n, y = data["n"], data[col]
    ok = (y > 0) & (n > 0)
    if np.count_nonzero(ok) < 2:
        note("skip %s: fewer than two positive data points" % name)
        return
    n, y = n[ok], y[ok]
    lo = f["n_from"] if not math.isnan(f["n_from"]) else n.min()
    hi = f["n_to"] if not math.isnan(f["n_to"]) else n.max()
    used = (n >= lo) & (n <= hi)

    fig, ax = new_axes(title, "n (triangles)", "tree size (nodes)")
    ax.plot(n, y, "-o", color="0.55", ms=5, lw=1, label="mean size (all n)")
    ax.plot(n[used], y[used], "o", color="C0", ms=8,
            label="used in fit (n = %g..%g)" % (lo, hi))
    xs = np.geomspace(lo, hi, 100)
    ax.plot(xs, f["a"] * xs ** f["c"], "-", color="C3", lw=2,
            label=r"fit: $%.3g\,n^{%.3g}$" % (f["a"], f["c"]))
    if not (math.isnan(f["paper_a"]) or math.isnan(f["paper_c"])):
        xs = np.geomspace(n.min(), n.max(), 100)
        ax.plot(xs, f["paper_a"] * xs ** f["paper_c"], "--", color="k", lw=1.2,
                label=r"paper: $%.3g\,n^{%.3g}$" % (f["paper_a"], f["paper_c"]))
    ax.set_xscale("log")
    ax.set_yscale("log")
    short_log_y(ax, y)
    # Label the x axis with the actual n values (thinned if there are many).
    ticks = n[:: max(1, int(math.ceil(len(n) / 12)))]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_locator(NullLocator())
    ax.grid(True, which="minor", axis="y", alpha=0.15)
    save(fig, ax, outdir, name, written)


def main(argv):
    if len(argv) != 2:
        print("usage: %s DIR" % os.path.basename(argv[0]), file=sys.stderr)
        return 2
    outdir = argv[1]
    spath = os.path.join(outdir, "summary.csv")
    try:
        data = read_summary(spath)
    except (OSError, ValueError, csv.Error) as e:
        print("error: cannot read %s: %s" % (spath, e), file=sys.stderr)
        return 2

    written = []
    line_plot(data, [("Trans.", "transparent_leaves"), ("Non-Trans.", "nontransparent_leaves"),
                     ("All", "leaves")],
              "Leaf nodes", "mean number of leaves", outdir, "fig07_leaves.png", written,
              counts=True)
    line_plot(data, [("height", "height")], "Height of Plücker space partition tree",
              "mean tree height", outdir, "fig08_height.png", written)
    line_plot(data, [("build time", "build_seconds")],
              "Building time of Plücker space partition tree", "mean build time (s)",
              outdir, "fig09_build_time.png", written)
    line_plot(data, TRIMS, "Average tree size for different trimming", "mean tree size (nodes)",
              outdir, "fig10_tree_size.png", written, counts=True)
    line_plot(data, TRIMS, "Average tree size for different trimming (log scale)",
              "mean tree size (nodes)", outdir, "fig11_tree_size_log.png", written, log=True)

    fit_figs = [("nodes", "none", "Average size of un-trimmed tree (log-log)",
                 "fig12_fit_untrimmed.png"),
                ("cg_nodes", "CG", "Average size of CG-trimmed tree (log-log)",
                 "fig13_fit_cg.png"),
                ("cgv_nodes", "CGV", "Average size of CGV-trimmed tree (log-log)",
                 "fig13b_fit_cgv.png")]
    fpath = os.path.join(outdir, "fits.csv")
    if len(np.unique(data["n"])) < 2:
        note("skip fit plots: only one n value in %s" % spath)
    elif not os.path.exists(fpath):
        note("skip fit plots: %s not found" % fpath)
    else:
        try:
            fits = read_fits(fpath)
        except (OSError, csv.Error) as e:
            note("skip fit plots: cannot read %s: %s" % (fpath, e))
            fits = None
        for col, trim, title, name in (fit_figs if fits is not None else []):
            # The optional CGV figure is skipped silently when its data is absent.
            if trim == "CGV" and not (has(data, col) and trim in fits):
                continue
            fit_plot(data, fits, col, trim, title, outdir, name, written)

    for path in written:
        print("wrote %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
