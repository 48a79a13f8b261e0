#!/usr/bin/env python3
"""Sets each run's two tests side by side: its final model's (test/) and its best-validated
model's (test-best/), as docs/results.md's section "The best-validated models" shows them.

    tools/best_vs_final.py results/table2

Prints, in Markdown: the per-run table (every run with both tests), a summary of where the
best-validated model scores higher or lower, and the per-method table of the rows whose runs all
have both tests (from the sweep's aggregate.csv and aggregate-best.csv). It reads only files that
`mthrl sweep` commits, so a clone without weights remakes the tables. Standard library only.
"""

import csv
import pathlib
import re
import sys


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def mean_of(cell):
    """The mean of a "mean(std)" cell, or of a "12.00%" one."""
    return float(re.match(r"-?[0-9.]+", cell).group(0))


def best_episode(eval_csv):
    """The episode of the first validation with the highest mean TR: the one model-best/ keeps
    (the runner replaces model-best/ only on a strictly higher TR)."""
    best, at = None, None
    for row in read_rows(eval_csv):
        tr = float(row["TR"])
        if best is None or tr > best:
            best, at = tr, int(row["episode"])
    return at


def last_episode(eval_csv):
    return int(read_rows(eval_csv)[-1]["episode"])


def run_name(run_dir):
    """method-sN from the run directory's name, method-sN-<hash>."""
    return run_dir.name.rsplit("-", 1)[0]


def complete_runs(sweep_dir):
    """The run directories stamped complete by `mthrl sweep` (not those under way, *.partial)."""
    return sorted(d for d in (sweep_dir / "runs").iterdir() if (d / "sweep-run.yaml").exists())


def per_run(sweep_dir):
    runs = []
    for run_dir in complete_runs(sweep_dir):
        best_table = run_dir / "test-best" / "table.csv"
        if not best_table.exists():
            continue
        final = read_rows(run_dir / "test" / "table.csv")[0]
        best = read_rows(best_table)[0]
        runs.append({
            "name": run_name(run_dir),
            "method": final["method"],
            "best_at": best_episode(run_dir / "eval.csv"),
            "last_at": last_episode(run_dir / "eval.csv"),
            "final_tr": mean_of(final["TR"]),
            "final_cr": mean_of(final["CR_episode"]),
            "best_tr": mean_of(best["TR"]),
            "best_cr": mean_of(best["CR_episode"]),
        })
    return runs


def print_per_run(runs):
    print("| run | best validation at episode | final model: TR | CR_episode "
          "| best-validated model: TR | CR_episode |")
    print("|:---|---:|---:|---:|---:|---:|")
    for r in runs:
        print(f"| {r['name']} | {r['best_at']} | {r['final_tr']:.2f} | {r['final_cr']:.0f}% "
              f"| {r['best_tr']:.2f} | {r['best_cr']:.0f}% |")


def print_summary(runs):
    differing = [r for r in runs if r["best_at"] != r["last_at"]]
    gains = [r["best_tr"] - r["final_tr"] for r in differing]
    higher = [g for g in gains if g > 0]
    lower = sorted((r for r in differing if r["best_tr"] < r["final_tr"]),
                   key=lambda r: r["best_tr"] - r["final_tr"])
    print(f"\n{len(runs)} runs with both tests; {len(differing)} validated best before their last "
          f"validation: higher at {len(higher)}", end="")
    if higher:
        print(f" (by {min(higher):.2f} to {max(higher):.2f} TR)", end="")
    print(f", lower at {len(lower)}", end="")
    if lower:
        print(" (" + ", ".join(f"{r['name']} by {r['final_tr'] - r['best_tr']:.2f}"
                               for r in lower) + ")", end="")
    print(f", equal at {len(differing) - len(higher) - len(lower)}.")


def aggregate(path):
    """{(stat, method): row} of an aggregate CSV."""
    return {(row["stat"], row["method"]): row for row in read_rows(path)}


def print_both_ways(sweep_dir, runs):
    final = aggregate(sweep_dir / "aggregate.csv")
    best = aggregate(sweep_dir / "aggregate-best.csv")
    complete = {}
    for run_dir in complete_runs(sweep_dir):
        method = read_rows(run_dir / "test" / "table.csv")[0]["method"]
        complete.setdefault(method, []).append((run_dir / "test-best" / "table.csv").exists())
    methods = [m for m in dict.fromkeys(method for _, method in final)
               if all(complete.get(m, [False])) and ("pooled", m) in best]
    print("\n| Method, all seeds | final: TR [seed spread] | CR_episode | CDD [m] "
          "| best-validated: TR [seed spread] | CR_episode | CDD [m] |")
    print("|:---|---:|---:|---:|---:|---:|---:|")
    for m in methods:
        cells = []
        for table in (final, best):
            pooled, spread = table[("pooled", m)], table[("seed_means", m)]
            cells.append(f"{mean_of(pooled['TR']):.2f} [{spread['TR'].split('(')[1][:-1]}] "
                         f"| {pooled['CR_episode']} | {mean_of(pooled['CDD']):.2f}")
        print(f"| {m} | {cells[0]} | {cells[1]} |")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: tools/best_vs_final.py SWEEP_DIR   (e.g. results/table2)")
    sweep_dir = pathlib.Path(sys.argv[1])
    if not (sweep_dir / "runs").is_dir():
        sys.exit(f"{sweep_dir}: no runs/ directory (not a sweep's output)")
    runs = per_run(sweep_dir)
    print_per_run(runs)
    print_summary(runs)
    print_both_ways(sweep_dir, runs)


if __name__ == "__main__":
    main()
