#!/usr/bin/env python3
"""Draws the paper-table benchmark's figures from its output folder:
samples.png (paths and time against the number of samples, windows 1-3-1)
and histogram-1-3-1.png (how many paths each planner found per run)."""
import csv
import json
import os
import statistics
import sys
from collections import Counter, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def samples_figure(folder):
    path = os.path.join(folder, "sweep.csv")
    if not os.path.exists(path):
        return
    paths, times = defaultdict(list), defaultdict(list)
    with open(path) as f:
        for row in csv.DictReader(f):
            n = int(row["samples"])
            paths[n].append(int(row["paths"]))
            times[n].append(float(row["time_ms"]))
    xs = sorted(paths)
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.plot(xs, [statistics.mean(paths[x]) for x in xs], "o-", label="mean")
    a.plot(xs, [statistics.median(paths[x]) for x in xs], "s--", label="median")
    a.axhline(3, color="grey", linestyle=":", label="ground truth")
    a.set_xlabel("samples")
    a.set_ylabel("distinct paths")
    a.legend()
    b.plot(xs, [statistics.median(times[x]) for x in xs], "o-")
    b.set_xlabel("samples")
    b.set_ylabel("median time [ms]")
    fig.suptitle("CTopPRM on windows 1-3-1: performance with the number of samples")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "samples.png"), dpi=100)


def histogram_figure(folder):
    counts = defaultdict(Counter)
    with open(os.path.join(folder, "runs.jsonl")) as f:
        for line in f:
            run = json.loads(line)
            if run["scene"] == "windows-1-3-1" and run["validator"] == "swept_sphere":
                counts[run["planner"]][len(run["paths"])] += 1
    if not counts:
        return
    planners = sorted(counts)
    top = max(max(c) for c in counts.values())
    width = 0.8 / len(planners)
    xs = list(range(0, top + 1))
    fig, ax = plt.subplots(figsize=(8, 4))
    for i, planner in enumerate(planners):
        offset = (i - (len(planners) - 1) / 2) * width
        ax.bar([x + offset for x in xs], [counts[planner][x] for x in xs], width, label=planner)
    ax.axvspan(3 - 0.45, 3 + 0.45, color="grey", alpha=0.15, label="ground truth (3)")
    ax.set_xticks(xs)
    ax.set_xlabel("paths found in one run")
    ax.set_ylabel("runs")
    ax.set_title("Number of paths found in 1-3-1")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "histogram-1-3-1.png"), dpi=100)


if __name__ == "__main__":
    samples_figure(sys.argv[1])
    histogram_figure(sys.argv[1])
