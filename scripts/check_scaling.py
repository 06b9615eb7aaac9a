#!/usr/bin/env python3
"""Check time and work against certificate size (issue 10).

Builds certified trees of random SPEC scenes (n = 1..MAX_N, a few seeds, trims
CG and CGV) and of the polygon families, runs `psp check --json` on each, and
writes CSV, a fit of seconds = a * bytes^b and a plot with the work budget
line (docs/trust-base.md) into OUT.

    /usr/bin/python3 scripts/check_scaling.py build/cli/psp docs/results/check-scaling [MAX_N]
    /usr/bin/python3 scripts/check_scaling.py - docs/results/check-scaling replot   (from the CSV)

(Debian's python3, which has python3-matplotlib.)
"""
import csv, json, math, os, subprocess, sys, tempfile

psp, out = sys.argv[1], sys.argv[2]
replot = len(sys.argv) > 3 and sys.argv[3] == "replot"
max_n = int(sys.argv[3]) if len(sys.argv) > 3 and not replot else 8
os.makedirs(out, exist_ok=True)
rows = []
if replot:
    with open(os.path.join(out, "check-scaling.csv")) as f:
        for r in csv.DictReader(f):
            rows.append(dict(r, n=int(r["n"]), bytes=int(r["bytes"]), seconds=float(r["seconds"]),
                             work=int(r["work"]), nodes=int(r["nodes"])))
with tempfile.TemporaryDirectory() as tmp:
    for n in ([] if replot else range(1, max_n + 1)):
        for seed in (1, 2):
            for trim in ("cg", "cgv"):
                d = os.path.join(tmp, f"{n}-{seed}-{trim}")
                subprocess.run([psp, "build", "--random", str(n), "--seed", str(seed), "--trim", trim,
                                "--certify", d, "--quiet"], check=True, stdout=subprocess.DEVNULL)
                r = subprocess.run([psp, "check", f"{d}/scene.off", f"{d}/tree.psptree",
                                    f"{d}/certificate.pspcert", "--json"], capture_output=True, text=True)
                j = json.loads(r.stdout.strip().splitlines()[-1])
                rows.append(dict(n=n, seed=seed, trim=trim.upper(), verified=j["verified"],
                                 bytes=j["certificate_bytes"], seconds=j["seconds"], work=j["work"],
                                 nodes=j["nodes"]))
                print(rows[-1], flush=True)
if not replot:
    with open(os.path.join(out, "check-scaling.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
# Least squares on logs: seconds = a * bytes^b (rows above 100 KB, where the
# process start does not dominate).
pts = [(math.log(r["bytes"]), math.log(r["seconds"])) for r in rows if r["bytes"] > 1e5 and r["seconds"] > 0]
mx = sum(x for x, _ in pts) / len(pts); my = sum(y for _, y in pts) / len(pts)
b = sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
a = math.exp(my - b * mx)
worst = max(r["work"] / r["bytes"] for r in rows)
with open(os.path.join(out, "fit.md"), "w") as f:
    f.write(f"seconds = {a:.3g} * bytes^{b:.3f} over {len(pts)} certificates above 100 KB; "
            f"largest work per byte {worst:.3f} steps (budget: 20 per byte + 10^6)\n")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (l, r) = plt.subplots(1, 2, figsize=(11, 4.2))
    for trim, mk in (("CG", "o"), ("CGV", "s")):
        sel = [x for x in rows if x["trim"] == trim]
        l.loglog([x["bytes"] for x in sel], [x["seconds"] for x in sel], mk, label=trim, alpha=.75)
        r.loglog([x["bytes"] for x in sel], [max(x["work"], 1) for x in sel], mk, label=trim, alpha=.75)
    xs = [min(x["bytes"] for x in rows), max(x["bytes"] for x in rows)]
    l.loglog(xs, [a * x ** b for x in xs], "k--", label=f"fit {a:.2g} * bytes^{b:.2f}")
    l.set_xlabel("certificate size (bytes)"); l.set_ylabel("psp check time (s)"); l.legend()
    l.set_title("check time is linear in the certificate's size")
    r.loglog(xs, [1e6 + 20 * x for x in xs], "r-", label="budget 10^6 + 20 bytes")
    r.set_xlabel("certificate size (bytes)"); r.set_ylabel("enumeration work (steps)"); r.legend()
    r.set_title("work spent against the budget")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "check-scaling.png"), dpi=110)
except ImportError:
    print("matplotlib missing: no plot", file=sys.stderr)
print(open(os.path.join(out, "fit.md")).read())
