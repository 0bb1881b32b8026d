"""The runner with a fake renderer: every job runs once, results are skipped on rerun,
failures and crashes lose only their own jobs, --jobs N runs N at once, progress has an ETA."""
import json
import os
import signal
import subprocess
import time

from .experiment_helpers import CLI, FAKE
from aperture_tools.experiments import experiment_file
from aperture_tools.experiments import results_table
from aperture_tools.experiments import job_runner


def run_cli(exp, *extra, env_extra=None, timeout=120):
    env = dict(os.environ)
    env.pop("APERTURE_BINARY", None)
    env.update(env_extra or {})
    return subprocess.run(CLI + ["run", exp, "--aperture", FAKE, "--no-report"] + list(extra),
                          capture_output=True, text=True, env=env, timeout=timeout)


def calls(log):
    if not os.path.exists(log):
        return []
    with open(log) as f:
        return [json.loads(line) for line in f]


def test_runs_every_job_once_then_skips(fake_experiment, tmp_path):
    log = str(tmp_path / "calls.jsonl")
    r = run_cli(fake_experiment, env_extra={"FAKE_LOG": log})
    assert r.returncode == 0, r.stderr
    e = experiment_file.load(fake_experiment)
    n = len(e.jobs_list()) + len(e.reference_jobs())
    assert n == 2 * 4 * 2 + 1
    assert len(calls(log)) == n
    # The reference renders first.
    assert "4096" in calls(log)[0]["argv"]
    # Progress: one line per job with an ETA, the last one 'done'.
    lines = [l for l in r.stderr.splitlines() if l.startswith("[")]
    assert len(lines) == n
    assert "ETA" in lines[1] and lines[-1].endswith("ETA done")
    assert any(":" in l.split("ETA ")[1] for l in lines[1:-1])  # a real time estimate, not '?'
    # The tidy table: one row per measured job, every one measured against the reference.
    with open(os.path.join(e.output, "results.json")) as f:
        rows = json.load(f)["rows"]
    assert len(rows) == len(e.jobs_list())
    assert all(row["status"] == "ok" and row["rel_mse"] > 0 for row in rows)
    with open(os.path.join(e.output, "results.csv")) as f:
        header = f.readline().strip().split(",")
        assert len(f.readlines()) == len(rows)
    for col in ("scene", "variant", "spp", "seconds", "device", "mse", "rel_mse", "smape", "pixel_p_value",
                "pixel_pass_fraction", "non_finite", "nonfinite_samples"):
        assert col in header
    # Direct is biased by 20% in the fake: its error does not fall like the path variant's.
    path = {row["budget"]: row["rel_mse"] for row in rows if row["variant"] == "path" and row["seed"] == 0}
    direct = {row["budget"]: row["rel_mse"] for row in rows if row["variant"] == "direct" and row["seed"] == 0}
    assert path[64] < path[1] / 10
    assert direct[64] > path[64] * 5
    assert all(row["pixel_test_passed"] for row in rows if row["variant"] == "path" and row["budget"] >= 4)
    assert not any(row["pixel_test_passed"] for row in rows if row["variant"] == "direct" and row["budget"] >= 16)

    # Second run: nothing renders.
    r2 = run_cli(fake_experiment, env_extra={"FAKE_LOG": log})
    assert r2.returncode == 0 and len(calls(log)) == n
    assert "%d finished before, 0 to run" % n in r2.stderr

    # A lost result reruns exactly that job.
    job = e.jobs_list()[5]
    os.remove(os.path.join(e.output, "jobs", job.name, "result.json"))
    run_cli(fake_experiment, env_extra={"FAKE_LOG": log})
    assert len(calls(log)) == n + 1
    assert calls(log)[-1]["argv"][2:] == job.render_args + ["--quiet", "--stats",
                                                             os.path.join(e.output, "jobs", job.name, "stats.json"),
                                                             "-o", os.path.join(e.output, "jobs", job.name,
                                                                                "image.exr")]


def test_edited_variant_reruns_only_its_jobs(fake_experiment, tmp_path):
    log = str(tmp_path / "calls.jsonl")
    assert run_cli(fake_experiment, env_extra={"FAKE_LOG": log}).returncode == 0
    before = len(calls(log))
    with open(fake_experiment) as f:
        text = f.read()
    with open(fake_experiment, "w") as f:
        f.write(text.replace('integrator = "direct"', 'integrator = "direct"\n    max-depth = 3'))
    assert run_cli(fake_experiment, env_extra={"FAKE_LOG": log}).returncode == 0
    new = calls(log)[before:]
    assert len(new) == 4 * 2 and all("--max-depth" in c["argv"] for c in new)


def test_failed_jobs_are_reported_and_retried(fake_experiment, tmp_path):
    log = str(tmp_path / "calls.jsonl")
    r = run_cli(fake_experiment, env_extra={"FAKE_LOG": log, "FAKE_FAIL_SEED": "1"})
    assert r.returncode == 1
    assert "8 jobs failed" in r.stderr and "FAILED" in r.stderr
    e = experiment_file.load(fake_experiment)
    rows = results_table.collect(e, job_runner.Layout(e.output))
    assert sorted({row["status"] for row in rows}) == ["failed", "ok"]
    assert all(row["status"] == "failed" for row in rows if row["seed"] == 1)
    first = len(calls(log))
    r = run_cli(fake_experiment, env_extra={"FAKE_LOG": log})
    assert r.returncode == 0, r.stderr
    assert len(calls(log)) == first + 8


def test_crash_loses_only_the_jobs_in_flight(fake_experiment, tmp_path):
    """SIGKILL the runner and its renders mid-experiment: finished results stay valid, the job
    in flight has no result, and the next run does exactly the rest."""
    log = str(tmp_path / "calls.jsonl")
    env = dict(os.environ, FAKE_LOG=log, FAKE_SLEEP="0.3")
    env.pop("APERTURE_BINARY", None)
    p = subprocess.Popen(CLI + ["run", fake_experiment, "--aperture", FAKE, "--no-report", "-q"],
                         env=env, start_new_session=True)
    e = experiment_file.load(fake_experiment)
    layout = job_runner.Layout(e.output)
    all_jobs = e.reference_jobs() + e.jobs_list()
    deadline = time.monotonic() + 60
    while sum(job_runner.load_result(layout, j) is not None for j in all_jobs) < 4:
        assert time.monotonic() < deadline and p.poll() is None
        time.sleep(0.05)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    done = [j for j in all_jobs if job_runner.load_result(layout, j) is not None]
    assert 4 <= len(done) < len(all_jobs)
    for j in done:  # every result that exists is complete
        with open(layout.result_path(j)) as f:
            assert json.load(f)["stats"]["spp"] >= 1
    started = len(calls(log))
    assert started - len(done) <= 1  # at most the one job in flight is lost
    r = run_cli(fake_experiment, env_extra={"FAKE_LOG": log})
    assert r.returncode == 0, r.stderr
    assert len(calls(log)) - started == len(all_jobs) - len(done)
    assert all(job_runner.load_result(layout, j) is not None for j in all_jobs)


def test_jobs_run_concurrently(fake_experiment, tmp_path):
    log = str(tmp_path / "calls.jsonl")
    t0 = time.monotonic()
    r = run_cli(fake_experiment, "--jobs", "3", env_extra={"FAKE_LOG": log, "FAKE_SLEEP": "0.4"})
    assert r.returncode == 0, r.stderr
    assert "3 at a time" in r.stderr
    starts = sorted(c["start"] for c in calls(log))
    # One at a time, each start follows the previous by more than the sleep; at once, not.
    assert sum(1 for i in range(len(starts) - 1) if starts[i + 1] - starts[i] < 0.4) >= len(starts) // 3
    assert time.monotonic() - t0 < len(starts) * 0.4 + 30
    rows = results_table.collect(experiment_file.load(fake_experiment), job_runner.Layout(experiment_file.load(fake_experiment).output))
    assert {row["concurrency"] for row in rows} == {3}


def test_time_budgets_and_exr_reference(tmp_path):
    from .experiment_helpers import write_experiment
    from aperture_tools import images
    import numpy as np
    yy, xx = np.mgrid[0:8, 0:8]
    truth = np.stack([0.2 + 0.6 * xx / 8, 0.3 + 0.5 * yy / 8, 0.5 + 0.0 * xx], axis=2)
    images.write_exr(str(tmp_path / "pov.exr"), truth)  # an exact reference, as from POV-Ray
    exp = write_experiment(str(tmp_path), """
        output = "out"
        [[scene]]
        name = "s"
        file = "scene.txt"
        reference = { exr = "pov.exr", label = "POV-Ray" }
        [variant.path]
        integrator = "path"
        [budget]
        seconds = [0.01, 0.1]
    """)
    r = run_cli(exp)
    assert r.returncode == 0, r.stderr
    e = experiment_file.load(exp)
    rows = results_table.collect(e, job_runner.Layout(e.output))
    assert [row["budget_kind"] for row in rows] == ["seconds", "seconds"]
    assert rows[0]["spp"] == 4 and rows[1]["spp"] == 40  # the fake's 400 spp per second
    assert rows[0]["reference"] == "POV-Ray" and rows[1]["rel_mse"] < rows[0]["rel_mse"]
    # A missing reference file is an error before anything renders.
    os.remove(str(tmp_path / "pov.exr"))
    r = run_cli(exp)
    assert r.returncode == 1 and "does not exist" in r.stderr


def test_command_reference_runs_once(tmp_path):
    from .experiment_helpers import write_experiment
    log = str(tmp_path / "calls.jsonl")
    exp = write_experiment(str(tmp_path), """
        output = "out"
        [[scene]]
        name = "s"
        file = "scene.txt"
        reference = { command = ["{python}", "%s", "render", "{scene}", "--spp", "5000", "--stats",
                                 "{dir}/stats.json", "-o", "{output}"], label = "external" }
        [variant.path]
        integrator = "path"
        [budget]
        spp = [4]
    """ % FAKE)
    for _ in range(2):
        r = run_cli(exp, env_extra={"FAKE_LOG": log})
        assert r.returncode == 0, r.stderr
    argvs = [c["argv"] for c in calls(log)]
    assert len(argvs) == 2 and "5000" in argvs[0] and "5000" not in argvs[1]  # the command ran once
    e = experiment_file.load(exp)
    row = results_table.collect(e, job_runner.Layout(e.output))[0]
    assert row["status"] == "ok" and row["reference"] == "external" and row["pixel_test_passed"]


def test_bad_file_exits_2(tmp_path):
    from .experiment_helpers import write_experiment
    exp = write_experiment(str(tmp_path), "[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\nspp=[1]\nx=1\n")
    r = run_cli(exp)
    assert r.returncode == 2 and "unknown key 'x'" in r.stderr


def test_cost_model_predicts_from_finished_jobs(fake_experiment):
    e = experiment_file.load(fake_experiment)
    m = job_runner.CostModel()
    jobs = e.jobs_list()
    assert m.predict(jobs[0]) is None
    j16 = next(j for j in jobs if j.spp == 16 and j.variant == "path")
    m.add(j16, {"wall_seconds": 2.5, "stats": {"spp": 16, "seconds": 1.6}})
    j64 = next(j for j in jobs if j.spp == 64 and j.variant == "path")
    assert abs(m.predict(j64) - (0.9 + 64 * 0.1)) < 1e-9
    jd = next(j for j in jobs if j.spp == 64 and j.variant == "direct")
    assert abs(m.predict(jd) - (0.9 + 6.4)) < 1e-9  # falls back to the scene's rate
