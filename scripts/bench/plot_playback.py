#!/usr/bin/python3
"""The seed's latency figure: % of voxels classified against the time since their creation, per
streaming method, from `playback --out CSV` files. Usage: plot_playback.py OUT.png LABEL=CSV..."""
import csv, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
fig, axis = plt.subplots(figsize=(7, 4.5))
for argument in sys.argv[2:]:
    label, path = argument.split("=", 1)
    rows = list(csv.DictReader(open(path)))
    latencies = sorted(float(r["latency_ms"]) for r in rows if r["latency_ms"])
    total = len(rows)
    axis.plot(latencies, [100.0 * (i + 1) / total for i in range(len(latencies))], label=label)
axis.set_xscale("log")
axis.set_xlabel("time from voxel creation to first classification (ms)")
axis.set_ylabel("% of voxels classified")
axis.grid(True, which="both", alpha=0.3)
axis.legend()
fig.tight_layout()
fig.savefig(out, dpi=90)
