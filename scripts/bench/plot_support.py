#!/usr/bin/python3
"""Plots bench-support CSVs: time per voxel and reads per voxel against the radius, per method.
Usage: scripts/bench/plot_support.py OUT.png TITLE=CSV[,CSV...] ...   (needs python3-matplotlib)"""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, panels = sys.argv[1], [arg.split("=", 1) for arg in sys.argv[2:]]
fig, axes = plt.subplots(2, len(panels), figsize=(5.5 * len(panels), 7), squeeze=False)
for column, (title, files) in enumerate(panels):
    rows = [row for path in files.split(",") for row in csv.DictReader(open(path))]
    for method in ["direct", "default", "optimized", "fast"]:
        mine = sorted((float(r["radius"]), r) for r in rows if r["method"] == method)
        if not mine:
            continue
        radii = [radius for radius, _ in mine]
        axes[0][column].plot(radii, [float(r["us_per_voxel"]) for _, r in mine], marker="o", label=method)
        axes[1][column].plot(radii, [float(r["reads_per_voxel"]) for _, r in mine], marker="o", label=method)
    axes[0][column].set_title(title)
    axes[0][column].set_yscale("log")
    axes[0][column].set_ylabel("time per voxel (us, 1 thread)")
    axes[1][column].set_yscale("log")
    axes[1][column].set_ylabel("reads per voxel")
    axes[1][column].set_xlabel("support radius (m), 0.1 m voxels")
    for axis in axes[:, column]:
        axis.grid(True, which="both", alpha=0.3)
        axis.legend()
fig.tight_layout()
fig.savefig(out, dpi=110)
