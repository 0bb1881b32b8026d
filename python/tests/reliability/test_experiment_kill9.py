"""The experiment runner's resumable jobs survive `kill -9` at any point: `aperture experiment
run` is killed at random moments (the runner alone, leaving its renders orphaned, or its whole
process group), rerun until it completes, and its results must equal an uninterrupted run's in
every column that does not measure time (~45 s on lavapipe).

Driven through the CLI, not by importing the runner. The random seed is printed; rerun one with
APERTURE_KILL9_SEED=S (and APERTURE_KILL9_KILLS=N for more kills than the default 6)."""
import csv
import os
import random
import shutil
import signal
import subprocess
import time

from aperture_tools import REPOSITORY_ROOT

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


def _log(folder):
    with open(os.path.join(folder, "log.txt"), errors="replace") as f:
        return f.read()[-3000:]


def test_kill9_resume_equals_uninterrupted_run(aperture_binary, tmp_path):
    seed = int(os.environ.get("APERTURE_KILL9_SEED", int(time.time())))
    max_kills = int(os.environ.get("APERTURE_KILL9_KILLS", 6))
    scene = os.path.join(REPOSITORY_ROOT, "scenes", "sampleScene.txt")
    rng = random.Random(seed)
    print(f"kill9: random seed {seed} (rerun with APERTURE_KILL9_SEED={seed})")
    root = str(tmp_path)
    try:
        clean = os.path.join(root, "clean")
        killed = os.path.join(root, "killed")
        os.makedirs(clean)
        os.makedirs(killed)
        with open(os.path.join(clean, "log.txt"), "w") as log:
            t0 = time.time()
            rc = start(aperture_binary, write_experiment(clean, scene), log).wait()
            full = time.time() - t0
        assert rc == 0, f"the uninterrupted run failed ({rc}):\n{_log(clean)}"
        print(f"kill9: uninterrupted run {full:.1f} s")

        experiment = write_experiment(killed, scene)
        kills = 0
        with open(os.path.join(killed, "log.txt"), "w") as log:
            for attempt in range(max_kills + 50):
                p = start(aperture_binary, experiment, log)
                if kills < max_kills:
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
                assert rc == 0, f"a resumed run failed ({rc}):\n{_log(killed)}"
                break
        # Orphaned renders of runner-only kills may still be finishing; wait them out so that
        # the folder cannot change under the comparison.
        time.sleep(1.0)
        a, b = results(clean), results(killed)
        differences = ["  clean:  %s\n  killed: %s" % (ra, rb) for ra, rb in zip(a, b) if ra != rb]
        if len(a) != len(b):
            differences.append(f"  {len(a)} rows against {len(b)}")
        assert not differences, ("results differ after kill -9 and resume (seed %d):\n" % seed
                                 + "\n".join(differences))
        leftovers = [os.path.join(d, f) for d, _, files in os.walk(os.path.join(killed, "out"))
                     for f in files if ".tmp" in f]
        print(f"kill9: {kills} kills; {len(b)} results equal to the uninterrupted run's; "
              f"{len(leftovers)} temporaries of killed renders left in job folders")
        assert kills > 0, "no kill landed before the run ended; nothing was tested"
    finally:
        # Two experiments' renders: not worth keeping in pytest's temporary folders.
        shutil.rmtree(root, ignore_errors=True)
