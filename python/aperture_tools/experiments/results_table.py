"""Turns finished jobs into the tidy table: one row per job, with its render statistics and
its error against the scene's reference (image_metrics.py). Writes results.csv and results.json."""
import csv
import io
import json
import os

from .. import image_metrics, images
from .job_runner import atomic_write_json, atomic_write_text, load_result

COLUMNS = [
    "experiment", "scene", "variant", "budget_kind", "budget", "seed", "status",
    "spp", "seconds", "wall_seconds", "samples_per_second", "device", "integrator", "max_depth",
    "width", "height", "reference",
    "mse", "rmse", "rel_mse", "smape", "mape", "reference_mse", "reference_rel_mse", "non_finite", "nonfinite_samples",
    "pixel_pass_fraction", "pixel_p_value", "pixel_p_min", "pixel_test_passed", "mean_z_max",
    "pixel_test_note",
    # Where the job's own image has no variance (--sampler sobol or stratified): the pixel test
    # of the mean of the seed replicas of its scene, variant and budget, with the variance of
    # that mean from their spread (the same on every row of the group).
    "replicas", "replica_pixel_pass_fraction", "replica_pixel_p_value", "replica_pixel_p_min",
    "replica_pixel_test_passed", "replica_pixel_mean_z_max", "replica_pixel_test_note",
    "concurrency", "job", "image",
]


def reference_path(experiment, layout, scene, variant):
    """(path or None, label) of the reference EXR for scene and variant."""
    ref = experiment.reference_for(scene, variant)
    if ref is None:
        return None, ""
    kind, what = ref
    if kind == "job":
        if load_result(layout, what) is None:
            return None, scene.reference.label
        return layout.image_path(what), scene.reference.label
    if kind == "exr":
        return (what if os.path.exists(what) else None), scene.reference.label
    p = os.path.join(layout.command_ref_dir(scene), "reference.exr")
    return (p if os.path.exists(p) else None), scene.reference.label


def _file_key(path):
    st = os.stat(path)
    return [os.path.abspath(path), st.st_mtime_ns, st.st_size]


_ref_cache = {}


def _read_cached(path):
    key = tuple(_file_key(path))
    if key not in _ref_cache:
        _ref_cache.clear() if len(_ref_cache) > 8 else None
        _ref_cache[key] = images.read_exr(path)
    return _ref_cache[key]


def job_metrics(layout, job, ref_path):
    """Metrics of job's image against ref_path, cached in the job's metrics.json (keyed by
    both files' path, mtime and size)."""
    image = layout.image_path(job)
    # "metrics": bumped when compare() gains a column, so older caches are recomputed.
    key = {"image": _file_key(image), "reference": _file_key(ref_path), "metrics": 3}
    cache = os.path.join(layout.job_dir(job), "metrics.json")
    try:
        with open(cache) as f:
            c = json.load(f)
        if c.get("key") == key:
            return c["metrics"]
    except (OSError, ValueError, KeyError):
        pass
    test = images.read_exr(image)
    ref = _read_cached(ref_path)
    if test.rgb.shape != ref.rgb.shape:
        raise RuntimeError("%s is %dx%d but its reference %s is %dx%d" % (
            image, test.width, test.height, ref_path, ref.width, ref.height))
    m = image_metrics.compare(test, ref)
    atomic_write_json(cache, {"key": key, "metrics": m})
    return m


def collect(experiment, layout):
    rows = []
    for job in experiment.jobs_list():
        row = {c: "" for c in COLUMNS}
        row.update(experiment=experiment.name, scene=job.scene.name, variant=job.variant,
                   budget_kind=job.budget_kind, budget=job.spp if job.spp is not None else job.seconds,
                   seed=job.seed, job=job.name)
        r = load_result(layout, job)
        if r is None:
            failed = os.path.exists(os.path.join(layout.job_dir(job), "failed.json"))
            row["status"] = "failed" if failed else "pending"
            rows.append(row)
            continue
        st = r["stats"]
        row.update(status="ok", spp=st.get("spp"), seconds=st.get("seconds"), wall_seconds=r.get("wall_seconds"),
                   samples_per_second=st.get("samples_per_second"), device=st.get("device"),
                   integrator=st.get("integrator"), max_depth=st.get("max_depth"), width=st.get("width"),
                   height=st.get("height"), nonfinite_samples=st.get("nonfinite_samples"),
                   concurrency=r.get("concurrency"),
                   image=os.path.relpath(layout.image_path(job), layout.out))
        ref_path, label = reference_path(experiment, layout, job.scene, job.variant)
        row["reference"] = label
        if ref_path is not None:
            row.update(job_metrics(layout, job, ref_path))
        else:
            row["status"] = "no-reference" if job.scene.reference is None else "reference-pending"
        rows.append(row)
    _replica_tests(layout, rows, experiment)
    return rows


def _replica_tests(layout, rows, experiment):
    """The pixel test across seed replicas for every (scene, variant, budget) whose images have
    no variance layer of their own: the only per-pixel test that means something there."""
    groups = {}
    for row in rows:
        if row["status"] == "ok" and row.get("pixel_test_note", "").startswith("the test image"):
            groups.setdefault((row["scene"], row["variant"], row["budget_kind"], row["budget"]), []).append(row)
    scenes = {s.name: s for s in experiment.scenes}
    for (scene, variant, _, _), group in groups.items():
        for row in group:
            row["replicas"] = len(group)
        if len(group) < 2:
            for row in group:
                row.update(image_metrics.not_applicable_columns(
                    "one seed: a replica test needs >= 2 seeds of the same budget", "replica_pixel"))
            continue
        ref_path, _ = reference_path(experiment, layout, scenes[scene], variant)
        if ref_path is None:
            continue
        replicas = [images.read_exr(os.path.join(layout.out, row["image"])) for row in group]
        columns = image_metrics.pixel_test_columns(
            image_metrics.replica_estimate(replicas), _read_cached(ref_path), "replica_pixel", replicas=True)
        for row in group:
            row.update(columns)


def write(rows, layout):
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    w.writeheader()
    for row in rows:
        w.writerow({k: ("%.9g" % v if isinstance(v, float) else v) for k, v in row.items()})
    atomic_write_text(os.path.join(layout.out, "results.csv"), buf.getvalue())
    clean = [{k: (None if isinstance(v, float) and v != v else v) for k, v in row.items()} for row in rows]
    atomic_write_json(os.path.join(layout.out, "results.json"), {"columns": COLUMNS, "rows": clean})
    return os.path.join(layout.out, "results.csv"), os.path.join(layout.out, "results.json")
