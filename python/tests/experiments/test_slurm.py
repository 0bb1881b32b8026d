"""`aperture experiment submit --slurm`: the slicing; the task bookkeeping with a stand-in
sbatch/squeue (a task killed mid-run, one never started, both resubmitted alone); and for real,
a one-node Slurm (slurm_cluster.py: munged, slurmctld, slurmd as this test's children) running a
tiny experiment as a job array through sbatch on the default device, with one task failing on
purpose, listed, resubmitted alone, and the merged results equal to a local run's."""
import json
import os
import re
import shutil
import subprocess
import tempfile
import time

import pytest

from .experiment_helpers import CLI, FAKE, ROOT, write_experiment
from aperture_tools import images
from aperture_tools.experiments import experiment_file
from aperture_tools.experiments import slurm
from . import slurm_cluster

TIMING = {"seconds", "wall_seconds", "samples_per_second", "concurrency"}


def test_slices_partition_the_work(fake_experiment):
    e = experiment_file.load(fake_experiment)
    keys = [k for k, _ in slurm.work_items(e)]
    assert len(keys) == 17 and len(set(keys)) == 17
    for n in (1, 2, 3, 5, 17):
        slices = [[k for k, _ in slurm.task_items(e, n, i)] for i in range(n)]
        assert sorted(sum(slices, [])) == sorted(keys)          # every item once
        assert slices == [[k for k, _ in slurm.task_items(experiment_file.load(fake_experiment), n, i)]
                          for i in range(n)]                     # the same from a fresh parse
    assert slurm.array_spec([0, 1, 2, 5, 7, 8]) == "0-2,5,7-8"
    assert slurm.array_spec([3], max_running=2) == "3%2"
    assert slurm.parse_indices("3,5") == [3, 5] and slurm.parse_indices("0-2,7") == [0, 1, 2, 7]
    for bad in ("x", "3-1", "-1", ""):
        with pytest.raises(slurm.SlurmError, match="--only-tasks"):
            slurm.parse_indices(bad)


def test_missing_slurm_is_an_error_that_names_the_package(monkeypatch, tmp_path):
    real = slurm_cluster.find
    monkeypatch.setattr(slurm_cluster, "find", lambda name: None if name == "slurmd" else real(name))
    assert slurm_cluster.missing_binaries() == ["slurmd (Debian package slurmd)"]
    with pytest.raises(RuntimeError, match=r"missing slurmd \(Debian package slurmd\).*quickstart"):
        slurm_cluster.Cluster(str(tmp_path)).start()


def _fake_slurm_bin(d, sbatch_log):
    """sbatch that records its argv and answers job id 77; squeue that knows no jobs; no sacct."""
    os.makedirs(d)
    for name, body in (("sbatch", 'echo "$*" >> %s\necho 77' % sbatch_log), ("squeue", "exit 0")):
        with open(os.path.join(d, name), "w") as f:
            f.write("#!/bin/sh\n%s\n" % body)
        os.chmod(os.path.join(d, name), 0o755)


def test_bookkeeping_with_stand_in_slurm(fake_experiment, tmp_path):
    sbatch_log = str(tmp_path / "sbatch.log")
    _fake_slurm_bin(str(tmp_path / "bin"), sbatch_log)
    env = dict(os.environ, PATH="%s:/usr/bin:/bin" % (tmp_path / "bin"))
    env.pop("APERTURE_BINARY", None)
    out = str(tmp_path / "shared")

    def cli(*a):
        return subprocess.run(CLI + list(a), capture_output=True, text=True, env=env,
                              timeout=120)

    r = cli("submit", fake_experiment, "--slurm", "--tasks", "4", "--results", out, "--aperture", FAKE,
            "--partition", "gpu", "--gpus-per-task", "1", "--setup", "module load vulkan")
    assert r.returncode == 0 and "submitted array job 77" in r.stderr, r.stderr
    with open(sbatch_log) as f:
        assert f.read().split()[:2] == ["--parsable", "--array=0-3"]
    with open(os.path.join(out, "slurm", "submit.sh")) as f:
        script = f.read()
    for line in ("#SBATCH --partition=gpu", "#SBATCH --gpus-per-task=1", "module load vulkan",
                 '--tasks 4 --index "${SLURM_ARRAY_TASK_ID}"'):
        assert line in script
    # Tasks 0 and 1 run (as Slurm would run them); 2 was killed mid-run (a marker that says
    # running); 3 never started.
    for i in (0, 1):
        r = cli("task", fake_experiment, "--results", out, "--aperture", FAKE, "--tasks", "4", "--index", str(i))
        assert r.returncode == 0, r.stderr
    with open(os.path.join(out, "slurm", "tasks", "2.json"), "w") as f:
        json.dump({"task": 2, "state": "running", "host": "node7"}, f)
    r = cli("report", fake_experiment, "--results", out)
    assert r.returncode == 0, r.stderr
    assert "slurm: 4 tasks (array job 77): 2 done, 2 failed" in r.stderr
    assert "task 2 FAILED: it started on node7 but never finished" in r.stderr
    assert "task 3 FAILED: it never started" in r.stderr and "--only-tasks 2,3" in r.stderr
    with open(os.path.join(out, "results.json")) as f:
        rows = json.load(f)["rows"]
    done = {k for i in (0, 1) for k, _ in slurm.task_items(experiment_file.load(fake_experiment), 4, i)}
    assert all((row["status"] == "ok") == (row["job"] in done) for row in rows)
    # A task count that disagrees with the manifest is refused (a stale array).
    r = cli("task", fake_experiment, "--results", out, "--aperture", FAKE, "--tasks", "3", "--index", "0")
    assert r.returncode == 1 and "now has 4 tasks" in r.stderr
    r = cli("resubmit", fake_experiment, "--results", out, "--time", "10")
    assert r.returncode == 0 and "submitted array job 77" in r.stderr, r.stderr + r.stdout
    with open(sbatch_log) as f:
        assert f.read().splitlines()[-1].split()[:2] == ["--parsable", "--array=2-3"]
    with open(os.path.join(out, "slurm", "submit.sh")) as f:
        script = f.read()
    assert "#SBATCH --partition=gpu" in script and "#SBATCH --time=10" in script  # kept + overridden
    r = cli("submit", fake_experiment, "--slurm", "--only-tasks", "4", "--results", out)
    assert r.returncode == 1 and "--only-tasks: 4 not in 0-3" in r.stderr


# -- for real --------------------------------------------------------------------------------
TINY = """
    name = "tiny_slurm"
    output = "out"
    [render]
    res = "16x16"
    [[scene]]
    name = "sample"
    file = "%s"
    reference = { spp = 64, seed = 99 }
    [variant.path]
    integrator = "path"
    [variant.direct]
    integrator = "direct"
    [budget]
    spp = [1, 4]
    seeds = [0, 1]
"""

# Renders through the real binary, except the one job it fails while FLAG exists: work item 8
# of 9 (direct, 4 spp, seed 1), which with 3 tasks is task 2's alone.
FLAKY = """#!/bin/sh
case " $* " in *" --dry-run "*) exec %(binary)s "$@";; esac  # the runner's flag check, not a render
echo "$*" >> %(log)s
if [ -e %(flag)s ]; then
  case " $* " in *" --integrator direct "*"--spp 4 "*"--seed 1 "*) echo "flaky: failing on purpose" >&2; exit 3;; esac
fi
exec %(binary)s "$@"
"""


def _wait_for_array(cluster, job_id, timeout=120):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        r = subprocess.run(["squeue", "-h", "-j", job_id, "-o", "%i %T"], capture_output=True, text=True,
                           env=cluster.env)
        if r.returncode == 0 and not r.stdout.strip():
            return
        time.sleep(0.5)
    raise AssertionError("array job %s still queued after %d s: %s\n%s" % (job_id, timeout, r.stdout, cluster.logs()))


def _submitted_id(stderr):
    m = re.search(r"submitted array job (\d+)", stderr)
    assert m, stderr
    return m.group(1)


def _rows(out):
    with open(os.path.join(out, "results.json")) as f:
        return {row["job"]: row for row in json.load(f)["rows"]}


def test_job_array_on_one_node_slurm_equals_local_run(aperture_binary, tmp_path):
    missing = slurm_cluster.missing_binaries()
    if missing:
        pytest.skip("the Slurm test needs %s (./quickstart.sh test installs them)" % ", ".join(missing))
    binary = aperture_binary
    exp = write_experiment(str(tmp_path), TINY % os.path.join(ROOT, "scenes", "sampleScene.txt"))
    env = dict(os.environ)
    env.pop("APERTURE_BINARY", None)  # the dispatch sets it to the binary itself
    local = str(tmp_path / "local")
    r = subprocess.run([binary, "experiment", "run", exp, "--out", local, "--no-report", "--quiet"],
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr

    log, flag, flaky = str(tmp_path / "renders.log"), str(tmp_path / "FAIL"), str(tmp_path / "flaky_aperture")
    with open(flaky, "w") as f:
        f.write(FLAKY % {"log": log, "flag": flag, "binary": binary})
    os.chmod(flaky, 0o755)
    open(flag, "w").close()
    shared = str(tmp_path / "shared")
    # A short folder: munged's socket path must fit in a sockaddr_un (108 bytes).
    cluster_dir = tempfile.mkdtemp(prefix="aperture-slurm-", dir="/tmp")
    cluster = slurm_cluster.Cluster(cluster_dir, cpus=2)
    started = []
    try:
        cluster.start()
        started = [p.pid for _, p in cluster.procs]
        env.update(SLURM_CONF=cluster.conf)

        def cli(*a, timeout=120):
            return subprocess.run([binary, "experiment"] + list(a), capture_output=True, text=True, env=env,
                                  timeout=timeout)

        r = cli("submit", exp, "--slurm", "--tasks", "3", "--results", shared, "--aperture", flaky,
                "--cpus-per-task", "1", "--time", "5")
        assert r.returncode == 0, r.stderr
        _wait_for_array(cluster, _submitted_id(r.stderr))
        r = cli("report", exp, "--results", shared)
        assert r.returncode == 0, r.stderr
        assert "slurm: 3 tasks" in r.stderr and "2 done, 1 failed" in r.stderr, r.stderr
        assert "task 2 FAILED: 1 jobs failed: sample/direct 4 spp seed 1" in r.stderr, r.stderr
        rows = _rows(shared)
        assert sorted(row["status"] for row in rows.values()) == ["failed"] + ["ok"] * 7
        with open(log) as f:
            assert len(f.readlines()) == 9  # every work item once

        os.remove(flag)
        r = cli("resubmit", exp, "--results", shared)
        assert r.returncode == 0 and "--array=2 " in r.stderr, r.stderr + r.stdout
        _wait_for_array(cluster, _submitted_id(r.stderr))
        r = cli("report", exp, "--results", shared)
        assert r.returncode == 0 and "3 done" in r.stderr and "FAILED" not in r.stderr, r.stderr
        with open(log) as f:
            assert len(f.readlines()) == 10  # only the failed job ran again
    finally:
        cluster.stop()
        shutil.rmtree(cluster_dir, ignore_errors=True)
    for pid in started:  # everything it started has ended and was reaped
        assert not os.path.exists("/proc/%d" % pid), pid

    # Same seeds, same renderer: the merged Slurm results are the local run's, number for number.
    ours, theirs = _rows(shared), _rows(local)
    assert sorted(ours) == sorted(theirs) and len(ours) == 8
    for job, row in ours.items():
        assert row["status"] == "ok"
        assert {k: v for k, v in row.items() if k not in TIMING} == \
            {k: v for k, v in theirs[job].items() if k not in TIMING}, job
        a = images.read_exr(os.path.join(shared, row["image"]))
        b = images.read_exr(os.path.join(local, row["image"]))
        assert (a.rgb == b.rgb).all(), job
