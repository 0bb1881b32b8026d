#!/usr/bin/python3
"""The experiment runner's resumable jobs survive `kill -9` at any point: `aperture experiment
run` is killed at random moments (the runner alone, leaving its renders orphaned, or its whole
process group), rerun until it completes, and its results must equal an uninterrupted run's in
every column that does not measure time.

usage: experiment_kill9_test.py APERTURE_BINARY SCENE [--kills N] [--seed S]
Exit status 0 when the results match, 1 otherwise (the differences are printed)."""
import argparse
import csv
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

# Columns that measure time (or derive from it) differ between any two runs.
TIMING_COLUMNS = {"seconds", "wall_seconds", "samples_per_second", "concurrency"}

EXPERIMENT = """name = "kill9"
output = "{out}"
[render]
res = "16x16"
[[scene]]
name = "sample"
file = "{scene}"
reference = {{ spp = 64, seed = 99 }}
[variant.path]
integrator = "path"
[variant.direct]
integrator = "direct"
[budget]
spp = [1, 4, 16]
seeds = 2
"""


def write_experiment(folder, scene):
    path = os.path.join(folder, "kill9.toml")
    with open(path, "w") as f:
        f.write(EXPERIMENT.format(out=os.path.join(folder, "out"), scene=scene))
    return path


def start(aperture, experiment, log):
    return subprocess.Popen([aperture, "experiment", "run", experiment, "--no-report"],
                            stdout=log, stderr=subprocess.STDOUT, start_new_session=True)


def results(folder):
    with open(os.path.join(folder, "out", "results.csv"), newline="") as f:
        rows = [{k: v for k, v in row.items() if k not in TIMING_COLUMNS}
                for row in csv.DictReader(f)]
    return sorted(rows, key=lambda r: r["job"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("aperture")
    ap.add_argument("scene")
    ap.add_argument("--kills", type=int, default=6)
    ap.add_argument("--seed", type=int, default=int(time.time()))
    args = ap.parse_args()
    rng = random.Random(args.seed)
    print(f"kill9: random seed {args.seed} (rerun with --seed {args.seed})")
    root = tempfile.mkdtemp(prefix="aperture_kill9_")
    try:
        clean = os.path.join(root, "clean")
        killed = os.path.join(root, "killed")
        os.makedirs(clean)
        os.makedirs(killed)
        with open(os.path.join(clean, "log.txt"), "w") as log:
            t0 = time.time()
            rc = start(args.aperture, write_experiment(clean, os.path.abspath(args.scene)), log).wait()
            full = time.time() - t0
        if rc != 0:
            print(f"kill9: the uninterrupted run failed ({rc}); see {clean}/log.txt")
            return 1
        print(f"kill9: uninterrupted run {full:.1f} s")

        experiment = write_experiment(killed, os.path.abspath(args.scene))
        kills = 0
        with open(os.path.join(killed, "log.txt"), "w") as log:
            for attempt in range(args.kills + 50):
                p = start(args.aperture, experiment, log)
                if kills < args.kills:
                    # Anywhere from start-up to well into the jobs: each rerun resumes, so it
                    # has less left; a kill that comes after the end just finds it finished.
                    time.sleep(rng.uniform(0.05, 0.5 * full))
                    if p.poll() is None:
                        group = kills % 2 == 1  # alternately the runner alone, or everything
                        if group:
                            os.killpg(p.pid, signal.SIGKILL)
                        else:
                            os.kill(p.pid, signal.SIGKILL)
                        p.wait()
                        kills += 1
                        print(f"kill9: killed {'the process group' if group else 'the runner'} "
                              f"(attempt {attempt + 1})")
                        continue
                rc = p.wait()
                if rc != 0:
                    print(f"kill9: a resumed run failed ({rc}); see {killed}/log.txt")
                    return 1
                break
        # Orphaned renders of runner-only kills may still be finishing; wait them out so that
        # the folder cannot change under the comparison.
        time.sleep(1.0)
        a, b = results(clean), results(killed)
        if a != b:
            print("kill9: results differ after kill -9 and resume:")
            for ra, rb in zip(a, b):
                if ra != rb:
                    print("  clean: ", ra, "\n  killed:", rb)
            if len(a) != len(b):
                print(f"  {len(a)} rows against {len(b)}")
            return 1
        leftovers = [os.path.join(d, f) for d, _, files in os.walk(os.path.join(killed, "out"))
                     for f in files if ".tmp" in f]
        print(f"kill9: {kills} kills; {len(b)} results equal to the uninterrupted run's; "
              f"{len(leftovers)} temporaries of killed renders left in job folders")
        if kills == 0:
            print("kill9: no kill landed before the run ended; nothing was tested")
            return 1
        return 0
    finally:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
