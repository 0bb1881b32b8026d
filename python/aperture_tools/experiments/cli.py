"""aperture experiment: run experiments (scenes x variants x budgets x seeds against
references) and report their convergence and error.

  aperture experiment run FILE [--jobs N] [--out DIR] [--aperture BIN] [--dry-run] [--no-report]
  aperture experiment report FILE [--out DIR] [--embed] [--exposure E]
  aperture experiment list FILE [--out DIR]      the jobs and whether each is finished
  aperture experiment compare TEST.exr REF.exr   the metrics and pixel test of two EXRs, as JSON
  aperture experiment submit FILE --slurm [--tasks N] [--partition P] [--gpus-per-task N] [--gres G]
      [--time T] [--results DIR] [--setup CMD] [--launcher CMD] [--only-tasks 3,5] [--dry-run]
                                                 a Slurm job array, each task a slice of the jobs
  aperture experiment resubmit FILE [options]    submit the failed Slurm tasks again

FILE is TOML (or JSON); its schema is in validation/experiments/README.md. `run` renders what
is not finished yet (a finished job has jobs/NAME/result.json), then writes results.csv,
results.json and report/index.html under the output folder. On Slurm, `report` merges what the
array tasks have finished so far and lists the failed tasks. Exit status: 0 done, 1 some job
failed or an error, 2 bad usage or a bad experiment file, 130 interrupted."""
import argparse
import json
import os
import sys


from . import experiment_file
from . import job_runner
from . import slurm


def _layout(args, experiment):
    return job_runner.Layout(args.out or experiment.output)


def cmd_run(args):
    experiment = experiment_file.load(args.file)
    layout = _layout(args, experiment)
    aperture = job_runner.find_aperture(args.aperture, experiment)
    jobs = args.jobs or experiment.jobs
    finished, failed = job_runner.run_experiment(experiment, layout, aperture, jobs, dry_run=args.dry_run,
                                             quiet=args.quiet, timeout=args.job_timeout)
    if args.dry_run:
        return 0
    status = _results_and_report(args, experiment, layout, report=not args.no_report)
    if failed:
        print("aperture experiment: %d jobs failed; rerun to retry them" % failed, file=sys.stderr)
        return 1
    return status


def _results_and_report(args, experiment, layout, report=True):
    from . import results_table
    rows = results_table.collect(experiment, layout)
    csv_path, json_path = results_table.write(rows, layout)
    if not args.quiet:
        print("wrote %s and %s" % (csv_path, json_path), file=sys.stderr)
    if report:
        from . import convergence_report
        path = convergence_report.write_report(experiment, layout, rows, embed=getattr(args, "embed", False),
                                       exposure=getattr(args, "exposure", 1.0))
        if not args.quiet:
            print("wrote %s" % path, file=sys.stderr)
    return 0


def cmd_report(args):
    experiment = experiment_file.load(args.file)
    layout = _layout(args, experiment)
    if not os.path.isdir(layout.out):
        print("aperture experiment: no results in %s (run the experiment first)" % layout.out, file=sys.stderr)
        return 1
    status = _results_and_report(args, experiment, layout, report=True)
    slurm.print_states(experiment, layout)
    return status


def _slurm_options(args):
    return {k: getattr(args, k) for k in SLURM_OPTION_NAMES if getattr(args, k, None) not in (None, [])}


def cmd_submit(args):
    if not args.slurm:
        print("aperture experiment submit: pass --slurm (Slurm is the one scheduler it submits to)", file=sys.stderr)
        return 2
    experiment = experiment_file.load(args.file)
    layout = _layout(args, experiment)
    aperture = job_runner.find_aperture(args.aperture, experiment)
    only = slurm.parse_indices(args.only_tasks) if args.only_tasks else None
    slurm.submit(experiment, layout, _slurm_options(args), aperture, ntasks=args.tasks, only=only,
                 dry_run=args.dry_run)
    return 0


def cmd_resubmit(args):
    """The tasks that failed, with the last submission's options (those given here override)."""
    experiment = experiment_file.load(args.file)
    layout = _layout(args, experiment)
    manifest = slurm.load_manifest(layout)
    if manifest is None or not manifest["submissions"]:
        print("aperture experiment resubmit: nothing was submitted into %s yet" % layout.out, file=sys.stderr)
        return 1
    failed = slurm.print_states(experiment, layout, stream=sys.stdout)
    if not failed:
        print("no failed tasks to resubmit")
        return 0
    last = manifest["submissions"][-1]
    opts = dict(last["options"])
    opts.update(_slurm_options(args))
    aperture = args.aperture and os.path.abspath(args.aperture) or last["aperture"]
    slurm.submit(experiment, layout, opts, aperture, only=failed, dry_run=args.dry_run)
    return 0


def cmd_task(args):
    experiment = experiment_file.load(args.file)
    layout = _layout(args, experiment)
    aperture = job_runner.find_aperture(args.aperture, experiment)
    return slurm.run_task(experiment, layout, aperture, args.tasks, args.index,
                          jobs_at_once=args.jobs or experiment.jobs, timeout=args.job_timeout)


def cmd_list(args):
    experiment = experiment_file.load(args.file)
    layout = _layout(args, experiment)
    all_jobs = experiment.reference_jobs() + experiment.jobs_list()
    done = 0
    for job in all_jobs:
        r = job_runner.load_result(layout, job)
        failed = os.path.exists(os.path.join(layout.job_dir(job), "failed.json"))
        state = "done" if r else "FAILED" if failed else "todo"
        done += bool(r)
        print("%-6s %-48s %s" % (state, job.describe(), " ".join(job.render_args)))
    print("%d of %d jobs finished; results in %s" % (done, len(all_jobs), layout.out))
    slurm.print_states(experiment, layout, stream=sys.stdout)
    return 0


SLURM_OPTION_NAMES = [d for d, _ in slurm.SBATCH_OPTIONS] + [
    "sbatch_arg", "setup", "launcher", "python", "max_running", "jobs", "job_timeout"]


def _add_slurm_options(p, resubmit=False):
    p.add_argument("file")
    p.add_argument("--out", "--results", dest="out",
                   help="the results folder, shared by the nodes (default: the file's `output`)")
    p.add_argument("--aperture", help="the aperture binary as the nodes see it (default: the one that ran this)")
    if not resubmit:
        p.add_argument("--slurm", action="store_true", help="submit to Slurm (sbatch --array)")
        p.add_argument("--tasks", type=int, help="array tasks, each a slice of the jobs (default: min(jobs, 32))")
        p.add_argument("--only-tasks", metavar="LIST", help="(re)submit only these task indices, e.g. 3,5 or 0-2")
    g = p.add_argument_group("Slurm (#SBATCH lines of the script)")
    for dest, flag in slurm.SBATCH_OPTIONS:
        g.add_argument(flag, dest=dest)
    g.add_argument("--sbatch-arg", action="append", metavar="ARG", help="another #SBATCH line, e.g. --exclusive")
    g.add_argument("--max-running", type=int, metavar="M", help="at most M tasks at once (--array=...%%M)")
    g = p.add_argument_group("each task's environment")
    g.add_argument("--setup", action="append", metavar="CMD",
                   help="a shell line before the runner, e.g. 'module load vulkan' (repeatable)")
    g.add_argument("--launcher", metavar="CMD", help="runs the runner inside, e.g. 'apptainer exec --nv aperture.sif'")
    g.add_argument("--python", help="the Python on the nodes (default: this one)")
    g.add_argument("--jobs", "-j", type=int, help="renders at once per task (default: the file's `jobs`)")
    g.add_argument("--job-timeout", type=float, help="seconds before a render is killed")
    p.add_argument("--dry-run", action="store_true", help="write the script and print the sbatch command only")


# `compare`'s exit status where the pixel test cannot be run (an image without the variance it
# needs): neither a pass nor a FAIL.
COMPARE_NOT_APPLICABLE = 3


def cmd_compare(args):
    """Metrics and the pixel test of one test image against the reference; with several test
    images (seed replicas of one render), of their mean, whose variance is the spread of the
    replica means: the test for images without a variance layer of their own."""
    from .. import image_metrics, images
    *tests, ref_path = [args.test] + args.more
    reference = images.read_exr(ref_path)
    replicas = [images.read_exr(t) for t in tests]
    test = replicas[0] if len(replicas) == 1 else image_metrics.replica_estimate(replicas)
    m = image_metrics.compare(test, reference, replicas=len(replicas) > 1)
    m["replicas"] = len(replicas)
    print(json.dumps(m, indent=2, sort_keys=True))
    if m["pixel_test_passed"] == image_metrics.NOT_APPLICABLE:
        print("pixel test: n/a: %s" % m["pixel_test_note"], file=sys.stderr)
        return COMPARE_NOT_APPLICABLE
    return 0 if m["pixel_test_passed"] else 1


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["time-to-error"]:  # its own options (time_to_error.py)
        from . import time_to_error
        return time_to_error.main(argv[1:], prog="aperture experiment time-to-error")
    ap = argparse.ArgumentParser(prog="aperture experiment", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("time-to-error", add_help=False,
                   help="the time each variant takes to reach a relMSE against a reference, the "
                        "reference's own noise taken off (aperture experiment time-to-error --help)")
    p = sub.add_parser("run", help="run the jobs that are not finished, then write results and the report")
    p.add_argument("file")
    p.add_argument("--jobs", "-j", type=int, default=None,
                   help="renders at once (default: the file's `jobs`, else 1: lavapipe uses every core)")
    p.add_argument("--out", help="output folder (default: the file's `output`)")
    p.add_argument("--aperture", help="the aperture binary (default: the one that ran this, else build/)")
    p.add_argument("--dry-run", action="store_true", help="list what would run")
    p.add_argument("--no-report", action="store_true", help="write results.csv/json but no HTML")
    p.add_argument("--job-timeout", type=float, default=None, help="seconds before a render is killed")
    p.add_argument("--embed", action="store_true", help="inline every image into index.html")
    p.add_argument("--exposure", type=float, default=1.0, help="scale before the sRGB previews")
    p.add_argument("--quiet", "-q", action="store_true")
    p.set_defaults(func=cmd_run)
    p = sub.add_parser("report", help="(re)write results.csv/json and report/index.html from finished jobs")
    p.add_argument("file")
    p.add_argument("--out", "--results", dest="out")
    p.add_argument("--embed", action="store_true", help="inline every image into index.html")
    p.add_argument("--exposure", type=float, default=1.0)
    p.add_argument("--quiet", "-q", action="store_true")
    p.set_defaults(func=cmd_report)
    p = sub.add_parser("list", help="the jobs and their state")
    p.add_argument("file")
    p.add_argument("--out", "--results", dest="out")
    p.set_defaults(func=cmd_list)
    p = sub.add_parser("compare", help="metrics and pixel test of TEST.exr against REF.exr (JSON); "
                       "with several TEST images (seed replicas), of their mean; exit 0 pass, 1 fail, "
                       "3 n/a (an image without the variance the test needs: the JSON says why)")
    p.add_argument("test")
    p.add_argument("more", nargs="+", metavar="... REF.exr")
    p.set_defaults(func=cmd_compare)
    p = sub.add_parser("submit", help="submit the jobs as a Slurm job array (--slurm)")
    _add_slurm_options(p)
    p.set_defaults(func=cmd_submit)
    p = sub.add_parser("resubmit", help="submit the failed Slurm tasks again (options override the last ones)")
    _add_slurm_options(p, resubmit=True)
    p.set_defaults(func=cmd_resubmit)
    p = sub.add_parser("task", help="run one Slurm array task's slice (what submit's script runs)")
    p.add_argument("file")
    p.add_argument("--out", "--results", dest="out")
    p.add_argument("--aperture")
    p.add_argument("--tasks", type=int, required=True, help="the array's task count")
    p.add_argument("--index", type=int, required=True, help="this task's index ($SLURM_ARRAY_TASK_ID)")
    p.add_argument("--jobs", "-j", type=int, default=None)
    p.add_argument("--job-timeout", type=float, default=None)
    p.set_defaults(func=cmd_task)
    args = ap.parse_args(argv)
    for name in ("jobs", "tasks", "max_running"):
        if getattr(args, name, None) is not None and getattr(args, name) < 1:
            ap.error("--%s must be at least 1" % name.replace("_", "-"))
    try:
        return args.func(args)
    except experiment_file.ExperimentError as e:
        print("aperture experiment: error: %s" % e, file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("aperture experiment: interrupted; finished jobs are kept, rerun to continue", file=sys.stderr)
        return 130
    except (RuntimeError, OSError, ValueError) as e:
        print("aperture experiment: error: %s" % e, file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
