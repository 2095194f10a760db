#!/usr/bin/python3
"""Normals of the peers on the synthetic surfaces, beside lidarscope's scale selection (issue 6).

Per set (same clouds, same run): mean normal angle error (degrees, unoriented) and time of
  lidarscope mitra (scale-eval), lidarscope at the best fixed radius of the sweep,
  Open3D estimate_normals (KNN 30, all cores), PCL pcl_normal_estimation at that best radius (one
  thread), CloudCompare -OCTREE_NORMALS AUTO (its own radius; time includes loading).
Usage: /usr/bin/python3 scripts/bench/normals_peers.py [--seeds 3] [--density 100] [--noise 0.02]
"""
import argparse, json, os, re, statistics, subprocess, tempfile, time
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
CLI = os.environ.get("LIDARSCOPE_CLI", os.path.join(ROOT, "build", "release", "app", "lidarscope-cli"))
PEERS = os.environ.get("LIDARSCOPE_PEERS", os.path.join(ROOT, "..", "shared", "peers"))
AREAS = {"plane": 16.0, "sphere": 12.566, "cylinder": 9.425, "crease": 18.475, "junction": 12.0}
SETS = [(s, 1.0) for s in AREAS] + [("cylinder", 30.0), ("crease", 30.0), ("junction", 30.0)]
FIXED = [0.2, 0.3, 0.4, 0.5, 0.6, 0.8]


def angle_error(truth, estimate):
    norms = np.linalg.norm(estimate, axis=1)
    cosine = np.abs(np.sum(truth * estimate, axis=1)) / np.where(norms > 0, norms, 1)
    angles = np.degrees(np.arccos(np.clip(cosine, 0, 1)))
    angles[~np.isfinite(angles) | (norms == 0) | ~np.isfinite(norms)] = 90.0
    return float(np.mean(angles))


def run(command, **kw):
    return subprocess.run(command, check=True, capture_output=True, text=True, **kw)


def main():
    import open3d as o3d
    parser = argparse.ArgumentParser()
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--density", type=float, default=100.0)
    parser.add_argument("--noise", type=float, default=0.02)
    args = parser.parse_args()
    names = ["mitra", "best fixed", "open3d knn30", "pcl best r", "cloudcompare auto"]
    print("set".ljust(22) + "".join(n.rjust(19) for n in names))
    with tempfile.TemporaryDirectory() as work:
        for shape, ratio in SETS:
            errors = {n: [] for n in names}
            times = {n: [] for n in names}
            for seed in range(1, args.seeds + 1):
                xyz = os.path.join(work, "cloud.xyz")
                run([CLI, "synthetic", shape, xyz, "--points", str(int(AREAS[shape] * args.density)),
                     "--noise", str(args.noise), "--density-ratio", str(ratio), "--seed", str(seed)])
                data = np.loadtxt(xyz, comments="#")
                points, truth = data[:, 0:3], data[:, 3:6]
                ours = json.loads(run([CLI, "scale-eval", xyz, "--noise", str(args.noise), "--select", "mitra",
                                       "--fixed", ",".join(map(str, FIXED)), "--json"]).stdout)["results"]
                best = min((k for k in ours if k.startswith("fixed:")), key=lambda k: ours[k]["mean_deg"])
                radius = float(best.split(":")[1])
                errors["mitra"].append(ours["mitra"]["mean_deg"]); times["mitra"].append(ours["mitra"]["select_s"])
                errors["best fixed"].append(ours[best]["mean_deg"]); times["best fixed"].append(ours[best]["select_s"])
                cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
                start = time.perf_counter()
                cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(30))
                times["open3d knn30"].append(time.perf_counter() - start)
                errors["open3d knn30"].append(angle_error(truth, np.asarray(cloud.normals)))
                pcd, out_pcd, out_xyz = (os.path.join(work, n) for n in ("in.pcd", "out.pcd", "out.xyz"))
                plain = os.path.join(work, "plain.xyz")
                np.savetxt(plain, points, fmt="%.9f")
                run(["/usr/bin/python3", os.path.join(PEERS, "to_pcd.py"), plain, pcd])
                log = run(["pcl_normal_estimation", pcd, out_pcd, "-radius", str(radius)]).stdout
                ms = float(re.search(r"Computed normals in ([0-9.]+) ms", log).group(1))
                times["pcl best r"].append(ms / 1000.0)
                run([CLI, "convert", out_pcd, out_xyz])
                pcl = np.loadtxt(out_xyz, comments="#")
                header = open(out_xyz).readline().split()[3:]
                cols = [i for i, h in enumerate(header) if h.split(":")[0] in ("normal_x", "normal_y", "normal_z")]
                errors["pcl best r"].append(angle_error(truth, pcl[:, cols]))
                asc = os.path.join(work, "cc.asc")
                cc = run(["CloudCompare", "-SILENT", "-NO_TIMESTAMP", "-AUTO_SAVE", "OFF", "-O", plain,
                          "-OCTREE_NORMALS", "AUTO", "-C_EXPORT_FMT", "ASC", "-SAVE_CLOUDS", "FILE", asc],
                         env=dict(os.environ, QT_QPA_PLATFORM="offscreen")).stdout
                times["cloudcompare auto"].append(float(re.search(r"finished in ([0-9.]+) s", cc).group(1)))
                errors["cloudcompare auto"].append(angle_error(truth, np.loadtxt(asc)[:, 3:6]))
            name = shape + ("" if ratio == 1.0 else f"-density{ratio:g}x")
            print(name.ljust(22) + "".join(f"{statistics.mean(errors[n]):6.2f} ({statistics.median(times[n]):5.2f}s)".rjust(19)
                                           for n in names))


if __name__ == "__main__":
    main()
