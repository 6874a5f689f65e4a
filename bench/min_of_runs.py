#!/usr/bin/env python3
"""Combine several outputs of gq_bench_predicates (same --n and --seed) into one table: for every
cell, the minimum ns/call over the runs, with the ratios recomputed from those minima. Useful on a
shared machine, where one run can be disturbed as a whole by other processes.

    for i in 1 2 3; do build-bench/bench/gq_bench_predicates > run$i.md; done
    bench/min_of_runs.py run1.md run2.md run3.md

The deterministic columns (agreement, plain wrong, filter fails, to GMP) are taken from the first
run, after checking that every run has the same ones.
"""
import sys


def tables(path):
    """{title: [(pred, category, [cells...])]} for the ns-per-call tables of one run."""
    out, title = {}, None
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("### "):
                title = line[4:]
                continue
            if not line.startswith("| ") or line.startswith("| predicate") or line.startswith("|---"):
                continue
            cells = [c.strip() for c in line.strip("|").split("|")]
            if len(cells) == 12:  # the main tables (12 columns)
                out.setdefault(title, []).append(cells)
    return out


def num(s):
    try:
        return float(s)
    except ValueError:
        return None


def ns(v):
    return f"{v:.2f}" if v < 10 else f"{v:.1f}" if v < 100 else f"{v:.0f}"


def main(paths):
    runs = [tables(p) for p in paths]
    first = runs[0]
    for title, rows in first.items():
        print(f"\n### {title} (minimum over {len(paths)} runs)\n")
        print("| predicate | category | gq ns | plain ns | CGAL ns | gq/plain | gq/CGAL | agree gq=CGAL "
              "| plain wrong | filter fails | too wide: GMP | gq ns per run |")
        print("|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|")
        for i, row in enumerate(rows):
            same = [r[title][i] for r in runs]
            for other in same[1:]:
                if other[:2] != row[:2] or other[7:11] != row[7:11]:
                    sys.exit(f"runs differ in {row[0]} / {row[1]}: use the same --n and --seed")
            gq = min(num(r[2]) for r in same)
            plain = min(num(r[3]) for r in same)
            cg = [num(r[4]) for r in same if num(r[4]) is not None]
            cgal = min(cg) if cg else None
            per_run = " / ".join(r[2] for r in same)
            print(f"| {row[0]} | {row[1]} | {ns(gq)} | {ns(plain)} | "
                  f"{'n/a' if cgal is None else ns(cgal)} | {gq / plain:.2f} | "
                  f"{'n/a' if cgal is None else f'{gq / cgal:.2f}'} | {row[7]} | {row[8]} | {row[9]} | "
                  f"{row[10]} | {per_run} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
