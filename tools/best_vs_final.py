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


def std_of(cell):
    """The std of a "mean(std)" cell, as written."""
    return cell.split("(")[1].rstrip(")")


def validation_episodes(eval_csv):
    """(best, last): the episode of the first validation with the highest mean TR, the one
    model-best/ keeps (the runner replaces model-best/ only on a strictly higher TR), and the
    episode of the last validation."""
    rows = read_rows(eval_csv)
    best = max(rows, key=lambda row: float(row["TR"]))  # max() keeps the first of equals
    return int(best["episode"]), int(rows[-1]["episode"])


def run_name(run_dir):
    """method-sN from the run directory's name, method-sN-<hash>."""
    return run_dir.name.rsplit("-", 1)[0]


def complete_runs(sweep_dir):
    """Every run stamped complete by `mthrl sweep` (not those under way, *.partial): its final
    model's test, and its best-validated model's where it has that test (else "best_tr" is None)."""
    runs = []
    for run_dir in sorted((sweep_dir / "runs").iterdir()):
        if not (run_dir / "sweep-run.yaml").exists():
            continue
        final = read_rows(run_dir / "test" / "table.csv")[0]
        best_table = run_dir / "test-best" / "table.csv"
        run = {"name": run_name(run_dir), "method": final["method"], "best_tr": None}
        if best_table.exists():
            best = read_rows(best_table)[0]
            best_at, last_at = validation_episodes(run_dir / "eval.csv")
            run.update(best_at=best_at, last_at=last_at, final_tr=mean_of(final["TR"]),
                       final_cr=mean_of(final["CR_episode"]), best_tr=mean_of(best["TR"]),
                       best_cr=mean_of(best["CR_episode"]))
        runs.append(run)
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
    lacking = {run["method"] for run in runs if run["best_tr"] is None}
    methods = [m for m in dict.fromkeys(method for _, method in final)
               if m not in lacking and ("pooled", m) in best]
    print("\n| Method, all seeds | final: TR [seed spread] | CR_episode | CDD [m] "
          "| best-validated: TR [seed spread] | CR_episode | CDD [m] |")
    print("|:---|---:|---:|---:|---:|---:|---:|")
    for m in methods:
        cells = []
        for table in (final, best):
            pooled, spread = table[("pooled", m)], table[("seed_means", m)]
            cells.append(f"{mean_of(pooled['TR']):.2f} [{std_of(spread['TR'])}] "
                         f"| {pooled['CR_episode']} | {mean_of(pooled['CDD']):.2f}")
        print(f"| {m} | {cells[0]} | {cells[1]} |")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: tools/best_vs_final.py SWEEP_DIR   (e.g. results/table2)")
    sweep_dir = pathlib.Path(sys.argv[1])
    if not (sweep_dir / "runs").is_dir():
        sys.exit(f"{sweep_dir}: no runs/ directory (not a sweep's output)")
    runs = complete_runs(sweep_dir)
    both = [run for run in runs if run["best_tr"] is not None]
    print_per_run(both)
    print_summary(both)
    print_both_ways(sweep_dir, runs)


if __name__ == "__main__":
    main()
