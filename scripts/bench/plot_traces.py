#!/usr/bin/python3
"""The seed's convergence figure: k against iteration of the Mitra selection for a few points of a
noisy synthetic cylinder (c1 = 1), undamped, with the seed's fixed gamma, and with ours (halved on
reversal). Usage: scripts/bench/plot_traces.py OUT.png   (needs python3-matplotlib)"""
import csv, os, subprocess, sys, tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.environ.get("LIDARSCOPE_CLI", os.path.join(HERE, "..", "..", "build", "release", "app", "lidarscope-cli"))
POINTS = [0, 150, 300, 450, 600, 750]
VARIANTS = [("no dampening (gamma 1)", ["--gamma", "1", "--fixed-gamma"]),
            ("seed: fixed gamma 0.5", ["--gamma", "0.5", "--fixed-gamma"]),
            ("ours: gamma 0.5, halved on reversal", ["--gamma", "0.5"])]

out = sys.argv[1]
fig, axes = plt.subplots(1, len(VARIANTS), figsize=(15, 4), sharey=True)
with tempfile.TemporaryDirectory() as work:
    cloud = os.path.join(work, "cylinder.ply")
    subprocess.run([CLI, "synthetic", "cylinder", cloud, "--points", "1900", "--noise", "0.02", "--seed", "2"],
                   check=True, capture_output=True)
    for axis, (title, flags) in zip(axes, VARIANTS):
        trace = os.path.join(work, "trace.csv")
        subprocess.run([CLI, "scales", cloud, os.path.join(work, "out.ply"), "--noise", "0.02", "--c1", "1",
                        "--max-iterations", "30", "--trace", ",".join(map(str, POINTS)), "--trace-out", trace] + flags,
                       check=True, capture_output=True)
        rows = list(csv.DictReader(open(trace)))
        for point in POINTS:
            steps = [r for r in rows if int(r["point"]) == point]
            axis.plot([int(r["iteration"]) for r in steps], [int(r["k"]) for r in steps], marker=".", label=f"point {point}")
        axis.set_title(title)
        axis.set_xlabel("iteration")
axes[0].set_ylabel("k (neighbours)")
axes[-1].legend(fontsize=8)
fig.suptitle("Mitra scale selection on a 0.5 m cylinder, 2 cm noise, 200 points/m^2, c1 = 1")
fig.tight_layout()
fig.savefig(out, dpi=90)
