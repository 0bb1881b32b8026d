"""Experiments on Slurm: `submit FILE --slurm` writes one sbatch script and submits it as a job
array; array task K of N runs the ordinary runner on work items K, K+N, K+2N, ... of the
experiment (command references, reference renders, then the measured jobs, in the runner's
order), so the slicing is a function of the file and N alone and any task can be rerun by
itself. Every task writes into the same (shared) results folder, which is safe because each
job has its own folder and its result.json is written atomically, last. Slurm state lives
under OUT/slurm/: manifest.json (task count, submissions), submit.sh, logs/, tasks/K.json."""
import json
import os
import shlex
import shutil
import socket
import subprocess
import sys
import time

from . import job_runner

from .. import PYTHON_ROOT
# Task states that mean Slurm still has the task (squeue's long names).
ACTIVE = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED", "RESIZING",
          "STAGE_OUT", "SIGNALING", "REQUEUE_HOLD", "REQUEUE_FED"}


class SlurmError(RuntimeError):
    pass


# -- slicing -------------------------------------------------------------------------------------
def work_items(experiment):
    """[(key, what)] in run order: ('SCENE__command', scene) for command references, then
    (job.name, job) for reference renders and measured jobs."""
    items = [(job_runner.command_reference_key(s), s) for s in experiment.scenes
             if s.reference is not None and s.reference.kind == "command"]
    return items + [(j.name, j) for j in experiment.reference_jobs() + experiment.jobs_list()]


def task_items(experiment, ntasks, index):
    """Task index's slice: every ntasks-th item from index on (round robin, so the expensive
    references and each seed's budgets spread over the tasks)."""
    return work_items(experiment)[index::ntasks]


def item_done(experiment, layout, what):
    if hasattr(what, "render_args"):
        return job_runner.load_result(layout, what) is not None
    return job_runner.command_reference_done(experiment, layout, what)


def parse_indices(text):
    """'3,5' or '0-3,7' -> sorted list of ints; errors name the bad part."""
    out = set()
    for part in str(text).split(","):
        part = part.strip()
        try:
            if "-" in part:
                a, b = (int(x) for x in part.split("-", 1))
                if a > b:
                    raise ValueError
                out.update(range(a, b + 1))
            else:
                out.add(int(part))
        except ValueError:
            raise SlurmError("--only-tasks: %r is not a task index or range like 3 or 0-3" % part) from None
    if not out or min(out) < 0:
        raise SlurmError("--only-tasks %s: give non-negative task indices" % text)
    return sorted(out)


def array_spec(indices, max_running=None):
    """[0,1,2,5] -> '0-2,5' (sbatch --array), with '%M' to let at most M run at once."""
    parts, start = [], None
    for i, v in enumerate(indices):
        if start is None:
            start = v
        if i + 1 == len(indices) or indices[i + 1] != v + 1:
            parts.append(str(start) if start == v else "%d-%d" % (start, v))
            start = None
    return ",".join(parts) + ("%%%d" % max_running if max_running else "")


# -- files under OUT/slurm -----------------------------------------------------------------------
def slurm_dir(layout):
    return os.path.join(layout.out, "slurm")


def manifest_path(layout):
    return os.path.join(slurm_dir(layout), "manifest.json")


def marker_path(layout, index):
    return os.path.join(slurm_dir(layout), "tasks", "%d.json" % index)


def log_path(layout, array_job_id, index):
    return os.path.join(slurm_dir(layout), "logs", "%s_%d.out" % (array_job_id, index))


def _read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        return None
    except ValueError as e:
        raise SlurmError("%s is not valid JSON (%s)" % (path, e)) from None


def load_manifest(layout):
    return _read_json(manifest_path(layout))


# -- the script ----------------------------------------------------------------------------------
SBATCH_OPTIONS = [  # (option dest, sbatch flag)
    ("partition", "--partition"), ("gpus_per_task", "--gpus-per-task"), ("gres", "--gres"),
    ("time", "--time"), ("cpus_per_task", "--cpus-per-task"), ("mem", "--mem"), ("account", "--account"),
    ("qos", "--qos"), ("constraint", "--constraint")]


def write_script(experiment, layout, ntasks, opts, aperture):
    """OUT/slurm/submit.sh: the #SBATCH lines from opts, opts['setup'] lines, then the task
    command (behind opts['launcher'], e.g. `apptainer exec --nv IMAGE`)."""
    lines = ["#!/bin/bash",
             "# Written by `aperture experiment submit` for %s: array task K of %d runs its slice" % (
                 experiment.path, ntasks),
             "# of the jobs into the shared results folder %s." % layout.out,
             "#SBATCH --job-name=%s" % ("aperture-" + experiment.name),
             "#SBATCH --output=%s" % os.path.join(slurm_dir(layout), "logs", "%A_%a.out"),
             "#SBATCH --ntasks=1"]
    for dest, flag in SBATCH_OPTIONS:
        if opts.get(dest) not in (None, ""):
            lines.append("#SBATCH %s=%s" % (flag, opts[dest]))
    for arg in opts.get("sbatch_arg") or []:
        lines.append("#SBATCH %s" % arg)
    # -e: a failing setup line stops the task; not -u, which breaks many module and conda scripts.
    lines += ["set -e", 'echo "aperture experiment task ${SLURM_ARRAY_TASK_ID} of %d on $(hostname)"' % ntasks]
    # The runner is the aperture_tools package of this checkout (the nodes share its path).
    lines.append("export PYTHONPATH=%s${PYTHONPATH:+:$PYTHONPATH}" % shlex.quote(PYTHON_ROOT))
    lines += list(opts.get("setup") or [])
    cmd = shlex.split(opts.get("launcher") or "") + [opts.get("python") or sys.executable, "-m", "aperture_tools.experiments", "task",
                                                      experiment.path, "--out", layout.out, "--tasks", str(ntasks),
                                                      "--index", "${SLURM_ARRAY_TASK_ID}", "--aperture", aperture]
    if opts.get("jobs"):
        cmd += ["--jobs", str(opts["jobs"])]
    if opts.get("job_timeout"):
        cmd += ["--job-timeout", str(opts["job_timeout"])]
    quoted = [('"%s"' % c) if c == "${SLURM_ARRAY_TASK_ID}" else shlex.quote(c) for c in cmd]
    lines.append("exec " + " ".join(quoted))
    path = os.path.join(slurm_dir(layout), "submit.sh")
    job_runner.atomic_write_text(path, "\n".join(lines) + "\n")
    os.chmod(path, 0o755)
    return path


def _tool(name):
    p = shutil.which(name)
    if p is None:
        raise SlurmError("%s is not on PATH: run this on a Slurm login node (Debian: apt-get install "
                         "slurm-client)" % name)
    return p


def submit(experiment, layout, opts, aperture, ntasks=None, only=None, dry_run=False, stream=None):
    """Writes the script and sbatch --array's it; returns the array job id ('' on dry_run).
    only: task indices to (re)submit, with the manifest's task count."""
    stream = stream or sys.stderr
    items = work_items(experiment)
    manifest = load_manifest(layout)
    if only is not None:
        if manifest is None:
            raise SlurmError("--only-tasks: %s has no Slurm submission yet (submit without it first)"
                             % manifest_path(layout))
        if ntasks is not None and ntasks != manifest["tasks"]:
            raise SlurmError("--tasks %d: the earlier submission in %s has %d tasks; a resubmission keeps "
                             "its slicing" % (ntasks, manifest_path(layout), manifest["tasks"]))
        ntasks = manifest["tasks"]
        bad = [i for i in only if i >= ntasks]
        if bad:
            raise SlurmError("--only-tasks: %s not in 0-%d" % (",".join(map(str, bad)), ntasks - 1))
        indices = only
    else:
        ntasks = min(ntasks or 32, len(items))
        if ntasks < 1:
            raise SlurmError("%s has no jobs to submit" % experiment.path)
        indices = list(range(ntasks))
    if manifest is not None:
        # Two tasks on the same slice would render the same jobs into the same folders.
        busy = [s for s in task_states(experiment, layout, manifest) if s["state"] in ("pending", "running")
                and (s["index"] in indices or ntasks != manifest["tasks"])]
        if busy:
            raise SlurmError("tasks %s of array job %s are still %s: wait, or scancel them first" % (
                ",".join(str(s["index"]) for s in busy), busy[0]["array_job_id"], busy[0]["state"]))
    for d in ("logs", "tasks"):
        os.makedirs(os.path.join(slurm_dir(layout), d), exist_ok=True)
    script = write_script(experiment, layout, ntasks, opts, aperture)
    argv = [shutil.which("sbatch") or "sbatch", "--parsable", "--array=" + array_spec(indices, opts.get("max_running")),
            script]
    print("%s: %d work items in %d tasks, submitting %s\n  %s" % (
        experiment.name, len(items), ntasks, array_spec(indices), " ".join(map(shlex.quote, argv))), file=stream)
    if dry_run:
        print("dry run: wrote %s, submitted nothing" % script, file=stream)
        return ""
    argv[0] = _tool("sbatch")
    if manifest is None or manifest["tasks"] != ntasks or manifest.get("experiment") != experiment.path:
        # A new slicing: the old markers describe other slices.
        manifest = {"experiment": experiment.path, "tasks": ntasks, "submissions": []}
        shutil.rmtree(os.path.join(slurm_dir(layout), "tasks"), ignore_errors=True)
        os.makedirs(os.path.join(slurm_dir(layout), "tasks"), exist_ok=True)
    # Written before sbatch: a task that starts at once checks its task count against it.
    job_runner.atomic_write_json(manifest_path(layout), manifest)
    for i in indices:  # a stale marker of an earlier attempt must not describe the new one
        try:
            os.remove(marker_path(layout, i))
        except FileNotFoundError:
            pass
    r = subprocess.run(argv, capture_output=True, text=True)
    if r.returncode != 0:
        raise SlurmError("sbatch failed (exit %d): %s" % (r.returncode, (r.stderr or r.stdout).strip()))
    job_id = r.stdout.strip().split(";")[0]
    manifest["submissions"].append({"array_job_id": job_id, "indices": indices, "script": script,
                                    "options": opts, "aperture": aperture, "sbatch": argv,
                                    "submitted": time.strftime("%Y-%m-%dT%H:%M:%S%z")})
    job_runner.atomic_write_json(manifest_path(layout), manifest)
    print("submitted array job %s; logs in %s; `aperture experiment report %s` merges what has finished" % (
        job_id, os.path.join(slurm_dir(layout), "logs"), experiment.path), file=stream)
    return job_id


# -- one array task ------------------------------------------------------------------------------
def run_task(experiment, layout, aperture, ntasks, index, jobs_at_once=1, timeout=None):
    """Runs task index's slice; writes OUT/slurm/tasks/INDEX.json when it starts and when it
    ends. Returns the exit status (1 when a job failed, so that Slurm records FAILED)."""
    manifest = load_manifest(layout)
    if manifest is not None and manifest["tasks"] != ntasks:
        raise SlurmError("task %d of %d: %s now has %d tasks (a newer submission); this array is stale" % (
            index, ntasks, manifest_path(layout), manifest["tasks"]))
    if not 0 <= index < ntasks:
        raise SlurmError("--index %d is not in 0-%d" % (index, ntasks - 1))
    keys = {k for k, _ in task_items(experiment, ntasks, index)}
    marker = {"task": index, "tasks": ntasks, "host": socket.gethostname(), "state": "running",
              "slurm_job_id": os.environ.get("SLURM_JOB_ID"), "array_job_id": os.environ.get("SLURM_ARRAY_JOB_ID"),
              "items": len(keys), "started": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    os.makedirs(os.path.dirname(marker_path(layout, index)), exist_ok=True)
    job_runner.atomic_write_json(marker_path(layout, index), marker)
    status, error = 0, None
    try:
        finished, failed = job_runner.run_experiment(experiment, layout, aperture, jobs_at_once, timeout=timeout,
                                                 selected=keys)
        status = 1 if failed else 0
    except (RuntimeError, OSError) as e:
        finished, failed, status, error = 0, 0, 1, str(e)
        print("aperture experiment task %d: error: %s" % (index, e), file=sys.stderr)
    marker.update(state="finished", exit_status=status, rendered=finished, failed=failed, error=error,
                  finished=time.strftime("%Y-%m-%dT%H:%M:%S%z"))
    job_runner.atomic_write_json(marker_path(layout, index), marker)
    return status


# -- state of the tasks --------------------------------------------------------------------------
def _squeue(job_ids):
    """({(array_job_id, index): STATE} of those arrays' tasks that Slurm still has, None) or
    (None, why) when Slurm cannot be asked from here."""
    if shutil.which("squeue") is None:
        return None, "no squeue here to ask Slurm"
    if not job_ids:
        return {}, None
    r = subprocess.run([shutil.which("squeue"), "-h", "-r", "-j", ",".join(job_ids), "-o", "%F|%K|%T"],
                       capture_output=True, text=True)
    out = {}
    if r.returncode != 0:
        if "invalid job id" not in r.stderr.lower():
            return None, "squeue failed: %s" % r.stderr.strip()
        # squeue rejects the whole list when one id has left its memory (MinJobAge): ask one by one.
        for j in job_ids if len(job_ids) > 1 else []:
            q, why = _squeue([j])
            if q is None:
                return None, why
            out.update(q)
        return out, None
    for line in r.stdout.splitlines():
        parts = line.strip().split("|")
        if len(parts) == 3 and parts[1].isdigit():
            out[(parts[0], int(parts[1]))] = parts[2]
    return out, None


def _sacct(job_ids):
    """{(array_job_id, index): (STATE, exit code)} from accounting, {} where it is off."""
    if not job_ids or shutil.which("sacct") is None:
        return {}
    r = subprocess.run([shutil.which("sacct"), "-n", "-P", "-X", "-j", ",".join(job_ids), "-o", "JobID,State,ExitCode"],
                       capture_output=True, text=True)
    out = {}
    for line in r.stdout.splitlines() if r.returncode == 0 else []:
        parts = line.split("|")
        if len(parts) == 3 and "_" in parts[0] and parts[0].split("_")[1].isdigit():
            out[(parts[0].split("_")[0], int(parts[0].split("_")[1]))] = (parts[1].split()[0], parts[2])
    return out


def task_states(experiment, layout, manifest=None):
    """One dict per task: index, state (done | pending | running | failed | not-submitted),
    detail, array_job_id, log, items, done, failed_jobs (describe() of jobs with failed.json)."""
    manifest = manifest or load_manifest(layout)
    if manifest is None:
        return []
    ntasks = manifest["tasks"]
    owner = {}  # index -> the latest submission that ran it
    for sub in manifest["submissions"]:
        for i in sub["indices"]:
            owner[i] = sub["array_job_id"]
    ids = sorted(set(owner.values()))
    queue, queue_error = _squeue(ids)
    acct = _sacct(ids)
    states = []
    for index in range(ntasks):
        items = task_items(experiment, ntasks, index)
        done = sum(1 for _, what in items if item_done(experiment, layout, what))
        failed_jobs = [what.describe() for _, what in items if hasattr(what, "render_args") and
                       job_runner.load_result(layout, what) is None and
                       os.path.exists(os.path.join(layout.job_dir(what), "failed.json"))]
        job_id = owner.get(index)
        s = {"index": index, "array_job_id": job_id, "items": len(items), "done": done,
             "failed_jobs": failed_jobs, "log": log_path(layout, job_id, index) if job_id else None}
        marker = _read_json(marker_path(layout, index)) or {}
        q = (queue or {}).get((job_id, index))
        if done == len(items):
            s.update(state="done", detail="%d of %d done" % (done, len(items)))
        elif job_id is None:
            s.update(state="not-submitted", detail="never submitted")
        elif q in ACTIVE:
            s.update(state="running" if q != "PENDING" else "pending", detail=q.lower())
        elif queue is None and marker.get("state") != "finished":
            s.update(state="unknown", detail=queue_error)
        else:
            why = []
            if (job_id, index) in acct:
                why.append("Slurm says %s (exit %s)" % acct[(job_id, index)])
            if marker.get("error"):
                why.append(marker["error"])
            if failed_jobs:
                why.append("%d jobs failed: %s" % (len(failed_jobs), ", ".join(failed_jobs[:3]) +
                                                   (", ..." if len(failed_jobs) > 3 else "")))
            if not marker:
                why.append("it never started (see its log)")
            elif marker.get("state") != "finished":
                why.append("it started on %s but never finished: killed, out of time or its node failed"
                           % marker.get("host"))
            elif not why:
                why.append("it finished, but %d of its %d items have no result now" % (len(items) - done, len(items)))
            s.update(state="failed", detail="; ".join(why))
        states.append(s)
    return states


def print_states(experiment, layout, stream=None):
    """The task summary `report` and `list` print; returns the failed task indices."""
    stream = stream or sys.stderr
    states = task_states(experiment, layout)
    if not states:
        return []
    counts = {}
    for s in states:
        counts[s["state"]] = counts.get(s["state"], 0) + 1
    ids = sorted({s["array_job_id"] for s in states if s["array_job_id"]})
    print("slurm: %d tasks (array job %s): %s" % (len(states), ", ".join(ids) or "-", ", ".join(
        "%d %s" % (n, k) for k, n in sorted(counts.items()))), file=stream)
    failed = [s["index"] for s in states if s["state"] == "failed"]
    for s in states:
        if s["state"] == "failed":
            print("  task %d FAILED: %s; log %s" % (s["index"], s["detail"], s["log"]), file=stream)
        elif s["state"] == "unknown":
            print("  task %d: state unknown (%s)" % (s["index"], s["detail"]), file=stream)
    if failed:
        print("resubmit them: aperture experiment resubmit %s   (or: aperture experiment submit %s --slurm "
              "--only-tasks %s)" % (experiment.path, experiment.path, ",".join(map(str, failed))), file=stream)
    return failed
