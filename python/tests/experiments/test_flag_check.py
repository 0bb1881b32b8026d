"""The runner dry-runs every distinct render command before the first job: a variant with a
flag combination the renderer refuses stops the experiment in seconds, naming the variant and
the flags, with nothing rendered (the real binary: the combination rules are its own)."""
import os
import subprocess
import time

from .experiment_helpers import CLI, ROOT, write_experiment

BAD_VARIANT = """
    name = "flags"
    output = "out"
    [render]
    res = "8x8"
    [[scene]]
    name = "sample"
    file = "%s"
    reference = { spp = 64 }
    [variant.path]
    integrator = "path"
    [variant.subgroup]
    compaction = "subgroup"
    [budget]
    spp = [1, 4]
    seeds = [0, 1]
"""


def test_a_bad_flag_combination_stops_the_run_before_any_render(aperture_binary, tmp_path):
    exp = write_experiment(str(tmp_path), BAD_VARIANT % os.path.join(ROOT, "scenes", "sampleScene.txt"))
    env = dict(os.environ)
    env.pop("APERTURE_BINARY", None)
    start = time.monotonic()
    r = subprocess.run(CLI + ["run", exp, "--aperture", aperture_binary, "--no-report"], capture_output=True,
                       text=True, env=env, timeout=120)
    seconds = time.monotonic() - start
    assert r.returncode == 1, r.stderr
    assert "variant subgroup, scene sample" in r.stderr, r.stderr
    assert "--compaction subgroup does not work with --renderer megakernel" in r.stderr, r.stderr
    assert "variant path" not in r.stderr  # the good variant passed its dry run
    # One dry run per scene x variant x budget (seeds share one): the reference, 2 budgets of
    # each variant; the bad variant's two fail, reported once with aperture's error line only.
    assert "2 of 5 distinct render commands" in r.stderr, r.stderr
    assert r.stderr.count("variant subgroup") == 1 and "usage:" not in r.stderr, r.stderr
    # Nothing rendered: no job folder, no reference, no image anywhere under the output.
    out = tmp_path / "out"
    images = [p for p in out.rglob("*") if p.suffix in (".exr", ".png", ".json")] if out.exists() else []
    assert images == [], images
    assert not (out / "jobs").exists() and not (out / "refs").exists()
    # Rendering the 9 jobs on lavapipe takes far longer than the dry runs (not a speed test:
    # a generous bound that only a runner rendering before it checks would exceed).
    assert seconds < 60, seconds


def test_dry_runs_pass_for_good_flags_and_the_runner_says_so(aperture_binary, tmp_path):
    good = BAD_VARIANT.replace('[variant.subgroup]\n    compaction = "subgroup"',
                               '[variant.wavefront]\n    integrator-impl = "wavefront"\n    compaction = "subgroup"')
    exp = write_experiment(str(tmp_path), good % os.path.join(ROOT, "scenes", "sampleScene.txt"))
    env = dict(os.environ)
    env.pop("APERTURE_BINARY", None)
    r = subprocess.run(CLI + ["run", exp, "--aperture", aperture_binary, "--dry-run"], capture_output=True,
                       text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "flags checked: 5 distinct render commands pass" in r.stderr, r.stderr
    assert not (tmp_path / "out" / "jobs").exists()
