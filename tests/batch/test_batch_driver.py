#!/usr/bin/python3
"""The Dask batch driver (scripts/batch/lidarscope_batch.py) for real: a dask.distributed
LocalCluster of two worker processes on loopback runs the tiles of the bundled Oakland excerpt;
the merged cloud equals one whole-cloud classify byte for byte, with the mixtures and with the
bundled forest, whose components are joined across tiles first. A worker killed mid-run loses
nothing: every tile is reported once, its output is there once, and the merge (every point once)
matches the whole run. Skipped (exit 77) where Dask is missing.

  test_batch_driver.py LIDARSCOPE_CLI SOURCE_DIR TEST_NAME
"""

import os
import subprocess
import sys
import tempfile
import threading
import time

try:
    from dask.distributed import Client, LocalCluster
except ImportError:
    print("SKIPPED: Dask is not installed (Debian 12: python3-dask python3-distributed)")
    sys.exit(77)

CLI, SOURCE = sys.argv[1], sys.argv[2]
DRIVER = os.path.join(SOURCE, "scripts", "batch", "lidarscope_batch.py")
SAMPLE = os.path.join(SOURCE, "samples", "oakland_part3_am_excerpt.xyz_label_conf")
MODEL = os.path.join(SOURCE, "resources", "models", "oakland_geometric.json")
# The results only: the voxel index numbers the grid a point was computed in.
FIELDS = "class,lidarscope_confidence,linearity,planarity,support_points"


def run(args, **kwargs):
    done = subprocess.run(args, capture_output=True, text=True, **kwargs)
    if done.returncode != 0:
        raise AssertionError("%s failed (%d): %s%s" % (" ".join(args), done.returncode,
                                                        done.stdout, done.stderr))
    return done.stdout


def prepare(work, model=("--model", MODEL), tile_size="25"):
    cloud = os.path.join(work, "am.las")
    run([CLI, "convert", SAMPLE, cloud])
    run([CLI, "tile", cloud, "--out", os.path.join(work, "tiles"), "--tile-size", tile_size])
    whole = os.path.join(work, "whole.las")
    run([CLI, "classify"] + list(model) + ["--fields", FIELDS, cloud, whole])
    with open(whole, "rb") as f:
        return f.read()


def driver(work, extra, cli=CLI, model=("--model", MODEL)):
    return [sys.executable, DRIVER, os.path.join(work, "tiles", "manifest.json"),
            "--outputs", os.path.join(work, "out"), "--out", os.path.join(work, "merged.las"),
            "--cli", cli] + extra + ["--", "classify"] + list(model) + ["--fields", FIELDS]


def progress_lines(stdout, step="classify"):
    """The driver's progress lines of one step: STEP DONE/ALL TILE ..."""
    return [line for line in stdout.splitlines()
            if line.startswith(step + " ") and "/" in line.split()[1]]


def tiles_reported(stdout, step="classify"):
    return [line.split()[2] for line in progress_lines(stdout, step)]


def check_merged(work, whole, stdout):
    with open(os.path.join(work, "merged.las"), "rb") as f:
        assert f.read() == whole, "the merged cloud differs from the whole-cloud run"
    names = sorted(tiles_reported(stdout))
    tiles = sorted(n[:-4] for n in os.listdir(os.path.join(work, "tiles")) if n.endswith(".las"))
    assert names == tiles, "each tile reported once: %s against %s" % (names, tiles)
    outputs = sorted(n[:-4] for n in os.listdir(os.path.join(work, "out")) if n.endswith(".las"))
    assert outputs == tiles, "one output per tile: %s" % outputs


def test_local_cluster_matches_the_whole_run():
    with tempfile.TemporaryDirectory() as work:
        whole = prepare(work)
        stdout = run(driver(work, ["--workers", "2"]))
        check_merged(work, whole, stdout)
        # Run again: every tile is already done, nothing runs twice.
        again = run(driver(work, ["--workers", "2"]))
        assert progress_lines(again), again
        assert all("already done" in line for line in progress_lines(again)), again


def test_the_bundled_forest_joins_components_across_tiles():
    with tempfile.TemporaryDirectory() as work:
        # The bundled forest reads the component context: parts, join, then classify; 12 m
        # tiles cut the excerpt's facade and trees.
        whole = prepare(work, model=(), tile_size="12")
        stdout = run(driver(work, ["--workers", "2"], model=()))
        check_merged(work, whole, stdout)
        assert sorted(tiles_reported(stdout, "parts")) == sorted(tiles_reported(stdout)), stdout


def test_a_worker_killed_mid_run_loses_no_tile():
    with tempfile.TemporaryDirectory() as work:
        whole = prepare(work)
        # Each tile takes half a second more, so that the kill lands while tiles run.
        slow = os.path.join(work, "slow-cli")
        with open(slow, "w") as f:
            f.write("#!/bin/sh\nsleep 0.5\nexec %s \"$@\"\n" % CLI)
        os.chmod(slow, 0o755)
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
        try:
            out = os.path.join(work, "out")
            killed = []

            def kill_one_worker():
                while not os.path.isdir(out) or \
                        sum(n.endswith(".json") for n in os.listdir(out)) < 2:
                    time.sleep(0.05)
                victim = sorted(client.scheduler_info()["workers"])[0]
                try:
                    client.run(os._exit, 1, workers=[victim])
                except Exception:
                    pass  # the worker died answering
                killed.append(victim)

            killer = threading.Thread(target=kill_one_worker)
            killer.start()
            stdout = run(driver(work, ["--scheduler", cluster.scheduler_address], cli=slow))
            killer.join()
            assert killed, "no worker was killed"
            check_merged(work, whole, stdout)
        finally:
            client.close()
            cluster.close()


if __name__ == "__main__":
    tests = {name: test for name, test in globals().items() if name.startswith("test_")}
    name = sys.argv[3]
    tests[name]()
    print("PASSED", name)
