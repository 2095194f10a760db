#!/usr/bin/python3
"""Runs a tiled batch (lidarscope-cli tile) on a Dask cluster: one task per tile, each running
lidarscope-cli on its worker, retried when it fails, with progress; then lidarscope-cli merge.

  lidarscope_batch.py TILES/manifest.json --outputs OUT [--out merged.las]
                      [--scheduler tcp://host:8786 | --workers 2] [--retries 2]
                      [--cli lidarscope-cli] [-- classify --model forest.json]

The command after `--` (default: classify) runs on every tile as
  lidarscope-cli COMMAND... --frame-origin X,Y,Z TILE OUT/TILE_NAME.las --json
with the manifest's frame origin; its JSON summary goes beside the output (OUT/TILE_NAME.json),
which merge checks (every tile computed with the same settings). A classifier that reads the
component context (the bundled forest) first gets its components joined across tiles: every
tile's classify --component-parts (OUT/component-parts/), then join-components
(OUT/joined-components/), then classify --joined-components. A tile whose output and summary
are already there is not run again, so a task that Dask runs twice (a worker lost after the
work) does the work once, and an interrupted batch resumes where it stopped.

Dask does the scheduling, the workers and the retries (no pool of our own): a local cluster of
--workers processes by default, or the scheduler at --scheduler (docs/user-guide.md has the
recipes for dask-scheduler/dask-worker across hosts and for a Slurm job array).
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time


def frame_origin(manifest):
    return ",".join(repr(float(c)) for c in manifest["origin"])


def run_step(cli, arguments, tile, summary, outputs):
    """One step of one tile on a worker: lidarscope-cli ARGUMENTS --json, its summary written
    last and atomically; skipped when the summary and the OUTPUTS are there (done before)."""
    if os.path.exists(summary) and all(os.path.exists(output) for output in outputs):
        return {"tile": tile["name"], "ran": False, "host": os.uname().nodename}
    started = time.time()
    run = subprocess.run([cli] + arguments + ["--json"], capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError("%s: lidarscope-cli failed (%d): %s"
                           % (tile["name"], run.returncode, run.stderr.strip()))
    partial = summary + ".part%d" % os.getpid()
    with open(partial, "w") as out:
        out.write(run.stdout)
    os.replace(partial, summary)
    return {"tile": tile["name"], "ran": True, "seconds": time.time() - started,
            "host": os.uname().nodename, "summary": json.loads(run.stdout)}


def run_tiles(client, step, tiles, make_step, retries, quiet):
    """Submits one task a tile to Dask and reports each as it ends; exits naming the failures."""
    from dask.distributed import as_completed
    futures = [client.submit(run_step, *make_step(tile), key="%s-%s" % (step, tile["name"]),
                             retries=retries, pure=False)
               for tile in tiles]
    done = 0
    failed = []
    for future in as_completed(futures):
        done += 1
        try:
            result = future.result()
            if not quiet:
                print("%s %d/%d %s %s on %s" % (step, done, len(futures), result["tile"],
                                                "done" if result["ran"] else "already done",
                                                result["host"]), flush=True)
        except Exception as error:  # the tile failed after its retries
            failed.append(str(error))
            print("%s %d/%d failed: %s" % (step, done, len(futures), error), file=sys.stderr,
                  flush=True)
    if failed:
        sys.exit("lidarscope_batch: %d of %d tiles failed to %s (the others are done; run "
                 "again to retry only those)" % (len(failed), len(futures), step))


def main(argv):
    split = argv.index("--") if "--" in argv else len(argv)
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("manifest", help="manifest.json of lidarscope-cli tile")
    parser.add_argument("--outputs", required=True, help="folder for the tiles' outputs")
    parser.add_argument("--out", help="the merged cloud (default: outputs stay as tiles)")
    parser.add_argument("--scheduler", help="a Dask scheduler, tcp://host:8786 (default: local)")
    parser.add_argument("--workers", type=int, default=2, help="local cluster's worker processes")
    parser.add_argument("--retries", type=int, default=2, help="retries of a failed tile")
    parser.add_argument("--cli", default=shutil.which("lidarscope-cli") or "lidarscope-cli",
                        help="lidarscope-cli on the workers (default: the one on PATH)")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    args = parser.parse_args(argv[:split])
    command = argv[split + 1:] or ["classify"]
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        sys.exit("lidarscope_batch: needs Dask (Debian 12: apt-get install python3-dask "
                 "python3-distributed)")
    with open(args.manifest) as f:
        manifest = json.load(f)
    if manifest.get("format") != "lidarscope-tiles":
        sys.exit("lidarscope_batch: %s is not a tile manifest" % args.manifest)
    tiles_dir = os.path.dirname(os.path.abspath(args.manifest))
    outputs_dir = os.path.abspath(args.outputs)
    os.makedirs(outputs_dir, exist_ok=True)
    cli = os.path.abspath(args.cli) if os.path.exists(args.cli) else args.cli

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
    try:
        tiles = manifest["tiles"]
        origin = ["--frame-origin", frame_origin(manifest)]
        tile_path = lambda tile: os.path.join(tiles_dir, tile["file"])
        joined_dir = None
        if command[0] == "classify":
            # A classifier that reads the component context needs its components joined
            # across tiles first (docs/algorithms.md, "Tiles"); the first tile says whether.
            parts_dir = os.path.join(outputs_dir, "component-parts")
            joined_dir = os.path.join(outputs_dir, "joined-components")
            os.makedirs(parts_dir, exist_ok=True)

            def parts_step(tile):
                parts = os.path.join(parts_dir, tile["name"] + ".parts")
                arguments = command + origin + ["--manifest", os.path.abspath(args.manifest),
                                                "--component-parts", parts, tile_path(tile)]
                return (cli, arguments, tile, os.path.join(parts_dir, tile["name"] + ".json"),
                        [parts])

            first = parts_step(tiles[0])
            client.submit(run_step, *first, key="probe", retries=args.retries,
                          pure=False).result()
            with open(first[3]) as f:
                needs_join = json.load(f)["component_context"]
            if needs_join:
                run_tiles(client, "parts", tiles, parts_step, args.retries, args.quiet)
                join = subprocess.run([cli, "join-components", args.manifest, "--parts",
                                       parts_dir, "--out", joined_dir])
                if join.returncode != 0:
                    sys.exit("lidarscope_batch: join-components failed")
            else:
                joined_dir = None

        def classify_step(tile):
            output = os.path.join(outputs_dir, tile["name"] + ".las")
            joined = ([] if joined_dir is None else
                      ["--joined-components",
                       os.path.join(joined_dir, tile["name"] + ".components")])
            return (cli, command + origin + joined + [tile_path(tile), output], tile,
                    os.path.join(outputs_dir, tile["name"] + ".json"), [output])

        run_tiles(client, command[0], tiles, classify_step, args.retries, args.quiet)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    merge = [cli, "merge", args.manifest, "--outputs", outputs_dir]
    if args.out:
        merge += ["--out", args.out]
    return subprocess.run(merge).returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
