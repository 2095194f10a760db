#!/usr/bin/python3
"""Plots an ndt-eval folder: ROC, accuracy and precision against the threshold, one column per cell
size, one line per model. Usage: scripts/bench/plot_ndt_eval.py DIR OUT.png TITLE"""
import csv, os, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

folder, out, title = sys.argv[1], sys.argv[2], sys.argv[3]
read = lambda name: list(csv.DictReader(open(os.path.join(folder, name))))
roc, accuracy, precision = read("roc.csv"), read("accuracy.csv"), read("precision.csv")
cells = sorted({float(r["cell"]) for r in roc})
models = list(dict.fromkeys(r["model"] for r in roc))
colours = {"ndt-grid": "tab:blue", "ndt-octree": "tab:green", "ndt-interp": "tab:red", "octomap": "tab:gray"}
fig, axes = plt.subplots(3, len(cells), figsize=(4 * len(cells), 10), squeeze=False)
for column, cell in enumerate(cells):
    for model in models:
        pick = lambda rows: [r for r in rows if r["model"] == model and float(r["cell"]) == cell]
        r = pick(roc)
        # (1, 1): everything called occupied, the end every ROC reaches (the CSV starts at threshold 0).
        axes[0][column].plot([float(p["fpr"]) for p in r] + [1.0], [float(p["tpr"]) for p in r] + [1.0],
                             color=colours.get(model), label=model)
        a = pick(accuracy)
        axes[1][column].plot([float(p["threshold"]) for p in a], [float(p["accuracy"]) for p in a], color=colours.get(model))
        p = pick(precision)
        axes[2][column].plot([float(q["threshold"]) for q in p], [float(q["precision"]) for q in p], color=colours.get(model))
    axes[0][column].set_title(f"cell {cell:g} m")
    axes[0][column].set_xlabel("false positive rate")
    axes[1][column].set_xlabel("threshold")
    axes[2][column].set_xlabel("threshold")
axes[0][0].set_ylabel("true positive rate")
axes[1][0].set_ylabel("accuracy")
axes[2][0].set_ylabel("precision")
axes[0][-1].legend(fontsize=8, loc="lower right")
fig.suptitle(title)
fig.tight_layout()
fig.savefig(out, dpi=80)
