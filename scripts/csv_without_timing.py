#!/usr/bin/env python3
"""Prints a CSV file without its timing columns (`seconds` and `*_seconds`),
to compare the rows of two runs of the same work: a merged set of shards and
one process (`psp experiment`'s scenes.csv, `psp pvs --csv`).

    csv_without_timing.py FILE
"""
import csv
import sys


def main():
    if len(sys.argv) != 2:
        print("usage: csv_without_timing.py FILE", file=sys.stderr)
        sys.exit(2)
    with open(sys.argv[1], newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows:
        return
    keep = [i for i, name in enumerate(rows[0]) if not (name == "seconds" or name.endswith("_seconds"))]
    out = csv.writer(sys.stdout, lineterminator="\n")
    for row in rows:
        out.writerow([row[i] for i in keep if i < len(row)])


if __name__ == "__main__":
    main()
