#!/usr/bin/python3
"""Plots and tables of psp_bench --sections visible,pvs --out DIR (issue 12):
from visible.csv, pvs.csv, goals_visible.csv and goals_pvs.csv in DIR it
writes

  visible_time_vs_triangles.png  per query: time against the scene's polygons
  visible_time_vs_culled.png     per query: time against the occluders left
                                 after shaft culling
  pvs.png                        PVS time and peak memory, jobs side by side
  results.md                     the three tables in markdown

answers coloured (VISIBLE, HIDDEN, over the budget). Debian's
python3-matplotlib (Agg); a missing CSV is skipped.

Usage: plot_query_bench.py DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"VISIBLE": "tab:green", "HIDDEN": "tab:red", "TIMEOUT": "tab:gray", "ERROR": "black"}
MARKERS = {"mesh": "o", "city": "s"}


def save(fig, out, name, written):
    """Lays the figure out, writes DIR/name at 120 dpi and notes the path."""
    fig.tight_layout()
    path = os.path.join(out, name)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    written.append(path)


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def scatter(ax, r, x_key, y_key, x_offset=0.0):
    """One point per query: colour by answer, marker by scene kind."""
    seen = set()
    r = [x for x in r if x.get(x_key, "") != "" and x.get(y_key, "") != ""]  # "": not known
    for kind in MARKERS:
        for answer, colour in COLOURS.items():
            sub = [x for x in r if x["kind"] == kind and x["answer"] == answer]
            if not sub:
                continue
            xs = [float(x[x_key]) + x_offset for x in sub]
            ys = [max(float(x[y_key]), 1e-2) for x in sub]
            label = f"{kind}: {answer}" + (" (stopped at the budget)" if answer == "TIMEOUT" else "")
            ax.scatter(xs, ys, c=colour, marker=MARKERS[kind], s=30, alpha=0.75,
                       edgecolors="black" if kind == "city" else "none", linewidths=0.5,
                       label=label if label not in seen else None)
            seen.add(label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.grid(True, which="both", alpha=0.3)


def goal_lines(ax):
    ax.axhline(10, color="tab:blue", ls="--", lw=1, label="goal: 10 ms (meshes <= 50k triangles)")
    ax.axhline(100, color="tab:purple", ls=":", lw=1, label="goal: 100 ms (10,000-box city)")


def visible_plots(out, r, written):
    answered = [x for x in r if x["answer"] != "ERROR"]
    if not answered:
        return
    # Targets with no part beyond the source are answered without a search
    # (0 cells): left out of the answer-only panel and of the next plot.
    searched = [x for x in answered if x["answer"] != "TIMEOUT" and int(x["cells"]) > 0]
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    scatter(a, answered, "triangles", "ms")
    a.set_title("From scratch (setup + answer)")
    scatter(b, searched, "triangles", "answer_ms")
    b.set_title("Query prepared (answer only; searched targets)")
    for ax in (a, b):
        goal_lines(ax)
        ax.set_xlabel("scene polygons (triangles for meshes, quads for cities)")
    a.set_ylabel("median time per query (ms)")
    a.legend(fontsize=7, loc="lower right")
    fig.suptitle("psp visible: time against scene size (2 shared cores)")
    save(fig, out, "visible_time_vs_triangles.png", written)

    # Queries stopped at the budget: their time so far (at least the budget),
    # against what culling keeps (the benchmark counts it for them).
    done = searched + [dict(x, answer_ms=x["ms"]) for x in answered if x["answer"] == "TIMEOUT"]
    if not done:
        return
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.6))
    scatter(a, done, "after_cull", "answer_ms")
    a.set_xlabel("occluders after shaft culling (summed over target faces searched)")
    a.set_ylabel("answer time (ms; TIMEOUT: the budget)")
    a.set_title("Median answer time (query prepared) against culling")
    a.legend(fontsize=7, loc="upper left")
    scatter(b, searched, "after_cull", "cells")
    b.set_xlabel("occluders after shaft culling")
    b.set_ylabel("cells of the search")
    b.set_title("Search cells against occluders after culling")
    save(fig, out, "visible_time_vs_culled.png", written)


def pvs_plot(out, r, written):
    if not r:
        return
    scenes = list(dict.fromkeys(x["scene"] for x in r))
    jobs = sorted({int(x["jobs"]) for x in r})
    width = 0.8 / max(1, len(jobs))
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for j, job in enumerate(jobs):
        xs, ts, ms, cpu = [], [], [], []
        for i, s in enumerate(scenes):
            hit = [x for x in r if x["scene"] == s and int(x["jobs"]) == job]
            if hit:
                xs.append(i + (j - (len(jobs) - 1) / 2) * width)
                ts.append(max(float(hit[0]["seconds"]), 1e-3))
                ms.append(float(hit[0]["peak_rss_mb"]))
                cpu.append(max(float(hit[0].get("cpu_seconds", 0) or 0), 1e-3))
        a.bar(xs, ts, width, label=f"jobs={job}")
        a.scatter(xs, cpu, marker="_", s=400, c="black", zorder=3, label="CPU seconds (all threads)" if j == 0 else None)
        b.bar(xs, ms, width, label=f"jobs={job}")
    a.set_yscale("log")
    a.axhline(10, color="tab:blue", ls="--", lw=1, label="goal: 10 s (1,000-box city)")
    a.axhline(30, color="tab:purple", ls=":", lw=1, label="goal: 30 s (terrain)")
    a.set_ylabel("seconds")
    a.set_title("PVS wall time (bars) and CPU time")
    b.set_ylabel("peak resident memory (MiB)")
    b.set_title("PVS peak memory (goal: < 1 GiB)")
    for ax in (a, b):
        ax.set_xticks(range(len(scenes)))
        ax.set_xticklabels(scenes)
        ax.grid(True, axis="y", which="both", alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, out, "pvs.png", written)


def table(r, columns):
    """A markdown table of the given (key, heading) columns."""
    lines = ["| " + " | ".join(h for _, h in columns) + " |", "|" + "---|" * len(columns)]
    for x in r:
        lines.append("| " + " | ".join(x.get(k, "") or "-" for k, _ in columns) + " |")
    return "\n".join(lines)


def short(v):
    if v == "":
        return v
    try:
        f = float(v)
    except ValueError:
        return v
    return f"{f:.3g}" if abs(f) < 1000 else f"{f:.0f}"


def markdown(out, visible, pvs, goals, written):
    if not (visible or pvs or goals):
        return
    parts = ["# psp_bench --sections visible,pvs: measured (docs/results/query/README.md says how)", ""]
    if goals:
        parts += ["## The issue's goals", "", table(goals, [("goal", "goal"), ("measured", "measured"),
                                                        ("verdict", "verdict"), ("detail", "detail")]), ""]
    if visible:
        v = [dict(x, **{k: short(x.get(k, "")) for k in ("ms", "geometry_ms", "setup_ms", "answer_ms", "prepared_ms",
                                                         "cull_ms", "search_ms")})
             for x in visible]
        parts += ["## Queries (`visible`)", "",
                  "ms: from scratch (geometry: the scene's SceneGeometry, once per scene whatever the source; "
                  "setup: the source's clipping and back faces; then the answer), median of the repeats; "
                  "prepared: setup + answer, as every query after the first on one scene costs; "
                  "after_cull: occluders left by shaft culling, in_play: those some line to the target can "
                  "cross (both summed over the target faces searched); TIMEOUT: stopped at the budget (ms is "
                  "then the time it ran).", "",
                  table(v, [("kind", "kind"), ("scene", "scene"), ("triangles", "polygons"), ("pose", "pose"),
                            ("target", "target"), ("answer", "answer"), ("repeats", "runs"), ("ms", "ms"),
                            ("geometry_ms", "geometry ms"), ("setup_ms", "setup ms"), ("answer_ms", "answer ms"),
                            ("prepared_ms", "prepared ms"), ("occluders", "occluders"),
                            ("after_cull", "after cull"), ("in_play", "in play"), ("cells", "cells"),
                            ("splits", "splits"), ("cull_ms", "cull ms"), ("search_ms", "search ms")]), ""]
    if pvs:
        p = [dict(x, **{k: short(x[k]) for k in ("seconds", "cpu_seconds", "cores_after", "peak_rss_mb", "base_rss_mb")
                        if k in x}) for x in pvs]
        parts += ["## Potentially visible sets (`pvs`)", "",
                  "peak MiB: the run's process (a fork of the benchmark, base MiB of it there before); "
                  "cpu s: user + system time of all its threads; cores: what two busy threads got right after "
                  "the run (the machine is shared: jobs=2 gains only when that is near 2).", "",
                  table(p, [("scene", "scene"), ("polygons", "polygons"), ("objects", "objects"),
                            ("source", "from"), ("jobs", "jobs"), ("status", "status"), ("seconds", "seconds"),
                            ("cpu_seconds", "cpu s"), ("cores_after", "cores"), ("peak_rss_mb", "peak MiB"), ("base_rss_mb", "base MiB"),
                            ("visible", "VISIBLE"), ("hidden", "HIDDEN"), ("cells", "cells")]), ""]
    path = os.path.join(out, "results.md")
    with open(path, "w") as f:
        f.write("\n".join(parts))
    written.append(path)


def main(out):
    written = []
    visible = rows(os.path.join(out, "visible.csv"))
    pvs = rows(os.path.join(out, "pvs.csv"))
    goals = rows(os.path.join(out, "goals_visible.csv")) + rows(os.path.join(out, "goals_pvs.csv"))
    visible_plots(out, visible, written)
    pvs_plot(out, pvs, written)
    markdown(out, visible, pvs, goals, written)
    for w in written:
        print("wrote", w)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
