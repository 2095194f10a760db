#!/usr/bin/python3
"""Normal error of scale selection against fixed scales on the synthetic surfaces (issue 6).

Generates every shape with `lidarscope-cli synthetic` for several seeds, runs `scale-eval` on each
and prints one table: per set and method, the mean over seeds of the mean (and median) angle error
in degrees. The best fixed scale of each set is marked. Usage:
  scripts/bench/scales_synthetic.py [--seeds 5] [--density 100] [--noise 0.02] [--ratio R] [--fixed LIST]
                                    [--csv OUT] [-- extra scale-eval flags]
With --ratio, every shape once at that density ratio (low x over high x) instead of the uniform
sets and the 30x ones: the dense, varying case is --density 2600 --noise 0.01 --ratio 10
--fixed 0.1,0.15,0.2,0.3,0.4.
"""
import argparse, json, os, statistics, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.environ.get("LIDARSCOPE_CLI", os.path.join(HERE, "..", "..", "build", "release", "app", "lidarscope-cli"))
# Surface areas (m^2) of the shapes in core/analysis/SyntheticSurfaces.cpp, to set a density.
AREAS = {"plane": 16.0, "sphere": 12.566, "cylinder": 9.425, "crease": 18.475, "junction": 12.0}
SETS = [(shape, 1.0) for shape in AREAS] + [("cylinder", 30.0), ("crease", 30.0), ("junction", 30.0)]
FIXED = "0.2,0.3,0.4,0.5,0.6,0.8"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--density", type=float, default=100.0, help="points per m^2 (mean)")
    parser.add_argument("--noise", type=float, default=0.02)
    parser.add_argument("--ratio", type=float, help="every shape at this density ratio only")
    parser.add_argument("--fixed", default=FIXED, help="fixed radii to compare (m)")
    parser.add_argument("--csv")
    parser.add_argument("extra", nargs="*", help="extra scale-eval flags (after --)")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as work:
        sets = SETS if args.ratio is None else [(shape, args.ratio) for shape in AREAS]
        for shape, ratio in sets:
            name = shape + ("" if ratio == 1.0 else f"-density{ratio:g}x")
            per_method = {}
            for seed in range(1, args.seeds + 1):
                cloud = os.path.join(work, f"{name}-{seed}.ply")
                points = int(AREAS[shape] * args.density)
                subprocess.run([CLI, "synthetic", shape, cloud, "--points", str(points), "--noise", str(args.noise),
                                "--density-ratio", str(ratio), "--seed", str(seed)], check=True, capture_output=True)
                out = subprocess.run([CLI, "scale-eval", cloud, "--noise", str(args.noise), "--fixed", args.fixed,
                                      "--fixed-k", "30", "--json"] + args.extra,
                                     check=True, capture_output=True, text=True).stdout
                for method, r in json.loads(out)["results"].items():
                    per_method.setdefault(method, []).append(r)
            for method, results in per_method.items():
                rows.append({"set": name, "method": method,
                             "mean_deg": statistics.mean(r["mean_deg"] for r in results),
                             "median_deg": statistics.mean(r["median_deg"] for r in results),
                             "radius": statistics.mean(r["median_radius"] for r in results),
                             "select_s": statistics.median(r["select_s"] for r in results)})
    methods = list(dict.fromkeys(r["method"] for r in rows))
    sets = list(dict.fromkeys(r["set"] for r in rows))
    print("set".ljust(26) + "".join(m.rjust(15) for m in methods))
    for s in sets:
        here = {r["method"]: r for r in rows if r["set"] == s}
        fixed = [m for m in methods if m.startswith("fixed:") or m.startswith("knn:")]
        best = min(fixed, key=lambda m: here[m]["mean_deg"])
        cells = "".join((f"{here[m]['mean_deg']:.2f}" + ("*" if m == best else " ")).rjust(15) for m in methods)
        print(s.ljust(26) + cells)
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("set,method,mean_deg,median_deg,median_radius,select_s\n")
            for r in rows:
                f.write(f"{r['set']},{r['method']},{r['mean_deg']:.4f},{r['median_deg']:.4f},{r['radius']:.4f},{r['select_s']:.4f}\n")


if __name__ == "__main__":
    sys.exit(main())
