"""aperture.render in-process: the CLI's options, errors and bits (on the default device,
lavapipe here), progress and Ctrl-C."""
import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from aperture_tools import REPOSITORY_ROOT, images

aperture = pytest.importorskip(
    "aperture", reason="the Python module is not built (ninja -C build aperture_python)")

SCENE = os.path.join(REPOSITORY_ROOT, "scenes", "sampleScene.txt")
FLAGS = dict(spp=8, res=(16, 16), seed=5, max_depth=3, quiet=True)


def test_the_module_is_the_fresh_build_when_ctest_names_it():
    folder = os.environ.get("APERTURE_MODULE_DIR")
    if not folder:
        pytest.skip("APERTURE_MODULE_DIR is not set (CTest sets it to the build's module)")
    assert os.path.dirname(aperture._ext.__file__) == os.path.abspath(folder)


def test_keywords_become_the_clis_flags():
    args = aperture.options_to_args("s.txt", max_depth=3, res=(64, 32), motion_blur=True,
                                    validate=False, device=None, output=["a.exr", "a.png"])
    assert args == ["s.txt", "--max-depth", "3", "--res", "64x32", "--motion-blur",
                    "-o", "a.exr", "-o", "a.png"]


@pytest.mark.parametrize("sampler", ["independent", "sobol"])
def test_image_equals_the_clis_exr_bit_for_bit(tmp_path, aperture_binary, sampler):
    img = aperture.render(SCENE, sampler=sampler, **FLAGS)
    assert img.rgb.shape == (16, 16, 3) and img.spp == 8
    exr, stats = str(tmp_path / "cli.exr"), str(tmp_path / "cli.json")
    subprocess.run([aperture_binary, "render"] + aperture.options_to_args(
        SCENE, sampler=sampler, output=exr, stats=stats, **FLAGS), check=True)
    cli = images.read_exr(exr)
    assert np.array_equal(img.rgb, cli.rgb)
    if sampler == "independent":
        assert img.variance.shape == (16, 16, 3)
        assert np.array_equal(img.variance, cli.variance)
    else:  # as the EXR: no variance layer, and the header says why
        assert img.variance is None and cli.variance is None
    assert img.attributes["aperture:variance"] == cli.attributes["aperture:variance"]
    with open(stats) as f:
        cli_stats = json.load(f)
    assert set(img.stats) == set(cli_stats)
    for key in ("spp", "width", "height", "seed", "max_depth", "sampler", "kernel_features"):
        assert img.stats[key] == cli_stats[key], key


def test_the_result_goes_into_the_metrics_as_it_is():
    from aperture_tools import image_metrics
    a = aperture.render(SCENE, **FLAGS)
    b = aperture.render(SCENE, **dict(FLAGS, seed=6))
    m = image_metrics.error_metrics(a, b)
    assert m["values"] == 16 * 16 * 3 and m["mse"] > 0.0
    assert image_metrics.pixel_test(a, b)["tested"] == 16 * 16 * 3


@pytest.mark.parametrize("options, flag", [
    (dict(max_depth=99), "--max-depth"),
    (dict(res=(0, 16)), "--res"),
    (dict(sampler="halton"), "--sampler"),
    (dict(bogus_flag=1), "--bogus-flag"),
])
def test_a_bad_option_raises_value_error_naming_the_flag(options, flag):
    with pytest.raises(ValueError, match=flag):
        aperture.render(SCENE, **options)
    with pytest.raises(ValueError, match=flag):
        aperture.check_options(SCENE, **options)


def test_a_bad_scene_names_its_file_and_line(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("CAMERA\nRES 16 16\nFOVY nonsense\n")
    with pytest.raises(aperture.SceneError, match=r"bad\.txt:\d+"):
        aperture.render(str(bad), quiet=True)


def test_an_unknown_device_is_the_clis_error():
    with pytest.raises(RuntimeError, match="no Vulkan device matches 'no-such-gpu'"):
        aperture.render(SCENE, device="no-such-gpu", **FLAGS)
    assert aperture.list_devices() and aperture.list_devices()[0].startswith("0: ")


def test_progress_is_called_after_each_batch_and_its_exception_stops_the_render():
    calls = []
    aperture.render(SCENE, progress=lambda spp, total, s: calls.append((spp, total)), **FLAGS)
    assert calls and calls[-1] == (8, 8)
    assert [c[0] for c in calls] == sorted(c[0] for c in calls)

    def stop(spp, total, seconds):
        raise LookupError("stop here")
    with pytest.raises(LookupError, match="stop here"):
        aperture.render(SCENE, progress=stop, **dict(FLAGS, spp=100000))


def test_ctrl_c_stops_at_the_next_batch_and_raises_keyboard_interrupt():
    """SIGINT from another thread while the render runs without the GIL: the next batch's
    progress call runs Python's handler and the render returns (in a child, so this test's own
    signal handling is left alone)."""
    script = textwrap.dedent("""
        import os, signal, sys, threading, time
        import aperture
        threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT)).start()
        start = time.monotonic()
        try:
            aperture.render(sys.argv[1], spp=1000000, res=(32, 32), time_limit=60, quiet=True)
        except KeyboardInterrupt:
            print("interrupted after %.1f s" % (time.monotonic() - start))
            sys.exit(3)
        sys.exit(0)
    """)
    r = subprocess.run([sys.executable, "-c", script, SCENE], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 3, r.stdout + r.stderr
    seconds = float(r.stdout.split()[2])
    assert 1.0 <= seconds < 30.0, r.stdout


BOX = {
    "Materials": {"light": {"TYPE": "Emitting", "RGB": [1, 1, 1], "EMITTANCE": 5},
                  "white": {"TYPE": "Diffuse", "RGB": [0.8, 0.8, 0.8]}},
    "Camera": {"RES": [16, 16], "FOVY": 45, "ITERATIONS": 8, "DEPTH": 4, "FILE": "box",
               "EYE": [0, 5, 10.5], "LOOKAT": [0, 5, 0], "UP": [0, 1, 0]},
    "Objects": [
        {"TYPE": "cube", "MATERIAL": "light", "TRANS": [0, 10, 0], "ROTAT": [0, 0, 0], "SCALE": [3, 0.3, 3]},
        {"TYPE": "cube", "MATERIAL": "white", "TRANS": [0, 0, 0], "ROTAT": [0, 0, 0], "SCALE": [10, 0.01, 10]},
        {"TYPE": "sphere", "MATERIAL": "white", "TRANS": [0, 3, 0], "ROTAT": [0, 0, 0], "SCALE": [3, 3, 3]},
    ],
}


def test_a_scene_from_python_objects_is_the_json_file_rendered_by_the_cli(tmp_path, aperture_binary):
    img = aperture.render(BOX, seed=2, quiet=True)
    assert img.rgb.shape == (16, 16, 3) and img.spp == 8 and img.rgb.max() > 0.0
    assert img.stats["scene"] == aperture.PYTHON_SCENE_NAME and img.stats["max_depth"] == 4
    path, exr = tmp_path / "box.json", str(tmp_path / "box.exr")
    path.write_text(json.dumps(BOX))
    subprocess.run([aperture_binary, "render", str(path), "--seed", "2", "--quiet", "-o", exr], check=True)
    assert np.array_equal(img.rgb, images.read_exr(exr).rgb)


def test_an_error_in_python_objects_names_its_line():
    bad = json.loads(json.dumps(BOX))
    bad["Objects"][2]["MATERIAL"] = "no_such_material"
    # The CLI's rule: a warning at the typo's line and column, an error with --strict.
    with pytest.raises(aperture.SceneError, match=r"python-scene\.json:\d+:\d+.*no_such_material"):
        aperture.render(bad, quiet=True, strict=True)
