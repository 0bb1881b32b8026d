"""Runs an experiment's jobs: references first, then every scene x variant x budget x seed,
`--jobs N` at a time, each an `aperture render SCENE ... --stats stats.json -o image.exr` in
its own folder. A job is finished when its result.json exists (written atomically, last), so
a rerun skips finished jobs and a crash loses at most the jobs in flight."""
import json
import os
import shutil
import subprocess
import sys
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

from .. import REPOSITORY_ROOT as ROOT


def atomic_write_text(path, text):
    tmp = "%s.tmp.%d.%d" % (path, os.getpid(), threading.get_ident())
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def atomic_write_json(path, obj):
    atomic_write_text(path, json.dumps(obj, indent=2, sort_keys=True) + "\n")


def find_aperture(explicit=None, experiment=None):
    """--aperture, then the experiment file's `aperture`, then $APERTURE_BINARY (set by
    `aperture experiment`), then a build tree at the repository root, then PATH."""
    for candidate in (explicit, experiment.aperture if experiment else None, os.environ.get("APERTURE_BINARY")):
        if candidate:
            return os.path.abspath(candidate)
    for build in ("build", "build-exp"):
        p = os.path.join(ROOT, build, "tracer", "cli", "aperture")
        if os.path.exists(p):
            return p
    p = shutil.which("aperture")
    if p:
        return p
    raise RuntimeError("cannot find the aperture binary: pass --aperture PATH")


def fmt_duration(s):
    if s is None:
        return "?"
    s = int(round(s))
    h, rem = divmod(s, 3600)
    m, sec = divmod(rem, 60)
    return "%d:%02d:%02d" % (h, m, sec) if h else "%d:%02d" % (m, sec)


class Layout:
    """Where an experiment's files go under its output folder."""

    def __init__(self, out):
        self.out = os.path.abspath(out)
        self.jobs = os.path.join(self.out, "jobs")
        self.refs = os.path.join(self.out, "refs")
        self.report = os.path.join(self.out, "report")

    def job_dir(self, job):
        return os.path.join(self.refs if job.is_reference else self.jobs, job.name)

    def result_path(self, job):
        return os.path.join(self.job_dir(job), "result.json")

    def image_path(self, job):
        return os.path.join(self.job_dir(job), "image.exr")

    def command_ref_dir(self, scene):
        return os.path.join(self.refs, scene.name + "__command")


def load_result(layout, job):
    path = layout.result_path(job)
    try:
        with open(path) as f:
            r = json.load(f)
    except (OSError, ValueError):
        return None
    # A result from different render arguments (an edited file) does not count.
    if r.get("hash") != job.hash or r.get("render_args") != job.render_args:
        return None
    if not os.path.exists(layout.image_path(job)):
        return None
    return r


class CostModel:
    """Predicts a job's wall time from finished ones: a time budget costs its seconds plus the
    start-up overhead; a spp budget costs overhead + spp x (seconds per spp of the same scene
    and variant, else of the same scene, else of any job)."""

    def __init__(self):
        self.per_spp = {}   # (scene, variant) -> [seconds per spp]
        self.overheads = []

    def add(self, job, result):
        st = result.get("stats", {})
        wall = result.get("wall_seconds")
        if wall is None or not st.get("spp"):
            return
        self.overheads.append(max(0.0, wall - float(st.get("seconds", 0.0))))
        self.per_spp.setdefault((job.scene.name, job.variant), []).append(float(st["seconds"]) / float(st["spp"]))

    def overhead(self):
        if not self.overheads:
            return 1.0
        s = sorted(self.overheads)
        return s[len(s) // 2]

    def predict(self, job):
        if job.seconds is not None:
            return job.seconds + self.overhead()
        rates = self.per_spp.get((job.scene.name, job.variant))
        if not rates:
            rates = [r for (s, _), rs in self.per_spp.items() if s == job.scene.name for r in rs]
        if not rates:
            rates = [r for rs in self.per_spp.values() for r in rs]
        if not rates:
            return None
        return self.overhead() + job.spp * sum(rates) / len(rates)


class Progress:
    def __init__(self, total, jobs_at_once, stream=None, quiet=False):
        self.total = total
        self.done = 0
        self.jobs_at_once = jobs_at_once
        self.start = time.monotonic()
        self.stream = stream or sys.stderr
        self.quiet = quiet
        self.lock = threading.Lock()

    def line(self, text):
        if not self.quiet:
            with self.lock:
                print(text, file=self.stream, flush=True)

    def finished(self, job, ok, wall, note, remaining_prediction):
        self.done += 1
        elapsed = time.monotonic() - self.start
        eta = None if remaining_prediction is None else remaining_prediction / self.jobs_at_once
        width = len(str(self.total))
        self.line("[%*d/%d] %s %s: %s in %.1f s | elapsed %s, ETA %s" % (
            width, self.done, self.total, "done" if ok else "FAILED", job.describe(), note, wall,
            fmt_duration(elapsed), "done" if self.done == self.total else fmt_duration(eta)))


def run_render(aperture, layout, job, concurrency, timeout=None):
    """Runs one job; returns (ok, result-or-error text). Writes image.exr, stats.json, log.txt
    and, last and atomically, result.json."""
    d = layout.job_dir(job)
    os.makedirs(d, exist_ok=True)
    for stale in ("result.json", "failed.json"):
        try:
            os.remove(os.path.join(d, stale))
        except FileNotFoundError:
            pass
    image, stats = layout.image_path(job), os.path.join(d, "stats.json")
    argv = [aperture, "render", job.scene.file] + job.render_args + \
        ["--quiet", "--stats", stats, "-o", image]
    start = time.monotonic()
    try:
        with open(os.path.join(d, "log.txt"), "w") as log:
            log.write(" ".join(argv) + "\n")
            log.flush()
            rc = subprocess.run(argv, stdout=log, stderr=subprocess.STDOUT, timeout=timeout).returncode
    except subprocess.TimeoutExpired:
        rc = "timeout"
    wall = time.monotonic() - start
    record = {"name": job.name, "hash": job.hash, "render_args": job.render_args, "argv": argv,
              "scene": job.scene.name, "scene_file": job.scene.file, "variant": job.variant,
              "budget_spp": job.spp, "budget_seconds": job.seconds, "seed": job.seed,
              "reference": job.is_reference, "wall_seconds": wall, "concurrency": concurrency,
              "exit_status": rc, "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    if rc != 0 or not os.path.exists(image) or not os.path.exists(stats):
        with open(os.path.join(d, "log.txt")) as f:
            tail = f.read()[-2000:]
        record["log_tail"] = tail
        atomic_write_json(os.path.join(d, "failed.json"), record)
        return False, record
    with open(stats) as f:
        record["stats"] = json.load(f)
    atomic_write_json(os.path.join(d, "result.json"), record)
    return True, record


def _without_seed(args):
    """The flags less `--seed N`: a seed never makes a combination bad, so one dry run covers
    every seed of a scene, variant and budget."""
    out, i = [], 0
    while i < len(args):
        if args[i] == "--seed" and i + 1 < len(args):
            i += 2
        else:
            out.append(args[i])
            i += 1
    return tuple(out)


def check_job_flags(aperture, jobs, workers=None, timeout=120):
    """Runs `aperture render SCENE FLAGS --dry-run` once for each distinct command of `jobs` (a
    dry run checks the flags and the scene and renders nothing, in well under a second), so that
    a bad flag combination stops the experiment before its first render instead of after hours
    of other jobs. Raises RuntimeError naming the variant, the scene and aperture's message."""
    distinct = {}
    for job in jobs:
        distinct.setdefault((job.scene.file, _without_seed(job.render_args)), job)

    def dry_run(job):
        argv = [aperture, "render", job.scene.file] + job.render_args + ["--quiet", "--dry-run"]
        try:
            r = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                               timeout=timeout)
        except subprocess.TimeoutExpired:
            return job, argv, "timeout", "no answer in %d s" % timeout
        return job, argv, r.returncode, r.stderr.strip()

    workers = workers or min(8, os.cpu_count() or 1)
    with ThreadPoolExecutor(max_workers=workers) as pool:
        answers = list(pool.map(dry_run, distinct.values()))
    # One line per variant and message (its budgets fail alike); aperture's first line is the
    # error, the usage text after it is left out.
    failures = {}
    for job, argv, rc, err in answers:
        if rc == 0:
            continue
        what = "reference of scene %s" % job.scene.name if job.is_reference else \
            "variant %s, scene %s" % (job.variant, job.scene.name)
        message = next((line for line in err.splitlines() if line.strip()), "(no message)")
        failures.setdefault((what, rc, message), []).append(argv)
    if failures:
        lines = ["%s: exited %s: %s\n    (%s)" % (what, rc, message, " ".join(argvs[0]))
                 for (what, rc, message), argvs in failures.items()]
        bad = sum(len(argvs) for argvs in failures.values())
        raise RuntimeError("%d of %d distinct render commands fail their dry run, so no job was started:\n  %s"
                           % (bad, len(answers), "\n  ".join(lines)))
    return len(answers)


def _command_reference_paths(experiment, layout, scene):
    d = layout.command_ref_dir(scene)
    output = os.path.join(d, "reference.exr")
    res = dict(experiment.base_flags(scene, None)).get("res", "")
    subs = {"scene": scene.file, "output": output, "dir": d, "root": ROOT, "res": res or "",
            "python": sys.executable}
    return d, output, os.path.join(d, "result.json"), [c.format(**subs) for c in scene.reference.command]


def command_reference_done(experiment, layout, scene):
    """Whether scene's reference command has run with its current argv (its marker says so)."""
    _, output, marker, argv = _command_reference_paths(experiment, layout, scene)
    try:
        with open(marker) as f:
            return json.load(f).get("argv") == argv and os.path.exists(output)
    except (OSError, ValueError):
        return False


def command_reference(experiment, layout, scene, dry_run=False):
    """Runs a scene's reference command once (skipped when its done marker exists); returns
    the EXR path."""
    d, output, marker, argv = _command_reference_paths(experiment, layout, scene)
    if command_reference_done(experiment, layout, scene):
        return output, False, None
    if dry_run:
        return output, True, argv
    os.makedirs(d, exist_ok=True)
    start = time.monotonic()
    with open(os.path.join(d, "log.txt"), "w") as log:
        log.write(" ".join(argv) + "\n")
        log.flush()
        rc = subprocess.run(argv, stdout=log, stderr=subprocess.STDOUT, cwd=experiment.base_dir).returncode
    if rc != 0 or not os.path.exists(output):
        raise RuntimeError("reference command for scene %s failed (exit %s); see %s" % (
            scene.name, rc, os.path.join(d, "log.txt")))
    atomic_write_json(marker, {"argv": argv, "wall_seconds": time.monotonic() - start})
    return output, True, argv


def command_reference_key(scene):
    """A command reference's name as a work item (its folder's name)."""
    return scene.name + "__command"


def run_experiment(experiment, layout, aperture, jobs_at_once=1, dry_run=False, quiet=False,
                   stream=None, timeout=None, selected=None):
    """Runs what is not finished. Returns (finished, failed) job counts of this call.
    selected: None for everything, else the set of work items to run (a job's name, or
    command_reference_key(scene)): a Slurm array task's slice."""
    stream = stream or sys.stderr
    os.makedirs(layout.out, exist_ok=True)
    all_jobs = [j for j in experiment.reference_jobs() + experiment.jobs_list()
                if selected is None or j.name in selected]
    model = CostModel()
    todo = []
    for job in all_jobs:
        r = load_result(layout, job)
        if r is None:
            todo.append(job)
        else:
            model.add(job, r)
    # Every command's flags first (a dry run each), before any reference or render starts.
    checked = check_job_flags(aperture, todo) if todo else 0
    if checked and not quiet:
        print("flags checked: %d distinct render commands pass aperture's --dry-run" % checked, file=stream)

    # Command references (POV-Ray and the like) run one at a time, before the renders.
    for scene in experiment.scenes:
        if scene.reference is not None and scene.reference.kind == "command" and \
                (selected is None or command_reference_key(scene) in selected):
            path, ran, argv = command_reference(experiment, layout, scene, dry_run)
            if ran and not quiet:
                print("%s reference %s: %s" % ("would run" if dry_run else "ran", scene.name, " ".join(argv)),
                      file=stream)
        if scene.reference is not None and scene.reference.kind == "exr" and not os.path.exists(scene.reference.path):
            raise RuntimeError("scene %s: reference EXR %s does not exist" % (scene.name, scene.reference.path))

    skipped = len(all_jobs) - len(todo)
    if not quiet:
        print("experiment %s: %d jobs, %d finished before, %d to run, %d at a time; aperture = %s; results in %s" % (
            experiment.name, len(all_jobs), skipped, len(todo), jobs_at_once, aperture, layout.out), file=stream)
    if dry_run:
        for job in todo:
            print("  would run: %s  (%s)" % (job.describe(), " ".join(job.render_args)), file=stream)
        return 0, 0
    if jobs_at_once > 1 and experiment.seconds and not quiet:
        print("note: %d jobs at once share the device, so time budgets and seconds measure a shared device"
              % jobs_at_once, file=stream)

    progress = Progress(len(todo), jobs_at_once, stream, quiet)
    # References first: the measured jobs do not need them to run, but a partial experiment
    # is only useful with its references.
    pending = list(todo)
    finished = failed = 0
    in_flight = {}

    def remaining_prediction():
        total = 0.0
        for j in pending + list(in_flight.values()):
            p = model.predict(j)
            if p is None:
                return None
            total += p
        return total

    pool = ThreadPoolExecutor(max_workers=jobs_at_once)
    try:
        while pending or in_flight:
            while pending and len(in_flight) < jobs_at_once:
                job = pending.pop(0)
                in_flight[pool.submit(run_render, aperture, layout, job, jobs_at_once, timeout)] = job
            done, _ = wait(list(in_flight), return_when=FIRST_COMPLETED)
            for fut in done:
                job = in_flight.pop(fut)
                ok, record = fut.result()
                if ok:
                    finished += 1
                    model.add(job, record)
                    st = record["stats"]
                    note = "%d spp, %.2f s rendering" % (st.get("spp", 0), st.get("seconds", 0.0))
                else:
                    failed += 1
                    note = "exit %s (see %s)" % (record["exit_status"], os.path.join(layout.job_dir(job), "log.txt"))
                progress.finished(job, ok, record["wall_seconds"], note, remaining_prediction())
    except KeyboardInterrupt:
        # The renders got the same SIGINT; they write what they have and exit 130, which does
        # not count as finished.
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown(wait=True)
    return finished, failed
