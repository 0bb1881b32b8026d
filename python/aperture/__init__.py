"""Aperture from Python: the renderer in-process, with the command line's options.

    import aperture
    img = aperture.render("scenes/sampleScene.txt", spp=16, res=(64, 64), sampler="sobol")
    img.rgb        # (H, W, 3) numpy array, linear radiance
    img.variance   # variance of the per-pixel mean (None unless sampler="independent")
    img.stats      # what `aperture render --stats FILE` writes, as a dict

Every keyword is an `aperture render` flag (`aperture render --help`): `max_depth=3` is
`--max-depth 3`, `res=(64, 64)` is `--res 64x64`, `motion_blur=True` is `--motion-blur`,
`output="a.exr"` is `-o a.exr` (a list repeats it). They are parsed by the CLI's own parser, so
a bad option raises ValueError with the CLI's message. The result is an
`aperture_tools.images.Image`, the one image type of the Python side, so it goes
straight into `aperture_tools.image_metrics`.
"""
import glob
import importlib.machinery
import importlib.util
import json
import os
import sys

from aperture_tools.images import Image

__all__ = ["render", "options_to_args", "list_devices", "check_options", "SceneError",
           "TextProgress", "render_usage"]


def _module_file(folder):
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        path = os.path.join(folder, "_aperture" + suffix)
        if os.path.exists(path):
            return path
    return None


def _load_file(path):
    spec = importlib.util.spec_from_file_location("aperture._aperture", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    sys.modules["aperture._aperture"] = module
    return module


def _load_extension():
    """The compiled half, _aperture: from APERTURE_MODULE_DIR where set (a CMake build's
    python_module/ folder: the tests take the fresh build's); else the newer of the copy inside
    this package (what pip installs) and build/python_module/ of this checkout (what ninja
    rebuilds, so an editable install never runs a stale copy)."""
    given = os.environ.get("APERTURE_MODULE_DIR")
    if given:
        path = _module_file(given)
        if path is None:
            raise ImportError("APERTURE_MODULE_DIR=%s holds no _aperture%s" % (
                given, importlib.machinery.EXTENSION_SUFFIXES[0]))
        return _load_file(path)
    here = os.path.dirname(os.path.abspath(__file__))
    build = os.path.join(os.path.dirname(os.path.dirname(here)), "build", "python_module")
    found = [p for p in (_module_file(here), _module_file(build)) if p]
    if found:
        return _load_file(max(found, key=os.path.getmtime))
    others = sorted(glob.glob(os.path.join(build, "_aperture*")) + glob.glob(os.path.join(here, "_aperture*")))
    raise ImportError(
        "aperture's compiled module _aperture%s is not built: `pip install --no-build-isolation "
        "-e python/` builds it, or `ninja -C build aperture_python` (needs pybind11-dev)%s" % (
            importlib.machinery.EXTENSION_SUFFIXES[0],
            "; found only %s, built for another Python" % ", ".join(others) if others else ""))


_ext = _load_extension()
SceneError = _ext.SceneError
render_usage = _ext.render_usage

# Keywords whose flag is not --the-keyword-with-dashes.
_FLAG_NAMES = {"output": "-o", "o": "-o"}


def options_to_args(scene, **options):
    """The `aperture render` argument list for scene and keyword options: names with
    underscores become --dashed-flags, True a bare flag, False and None nothing, a (w, h) pair
    for res WxH, a list a repeated flag."""
    args = [os.fspath(scene)]
    for name, value in options.items():
        flag = _FLAG_NAMES.get(name, "--" + name.replace("_", "-"))
        if value is None or value is False:
            continue
        if value is True:
            args.append(flag)
        elif name == "res" and isinstance(value, (tuple, list)):
            if len(value) != 2:
                raise ValueError("--res: expected (width, height), got %r" % (value,))
            args += [flag, "%dx%d" % tuple(value)]
        elif isinstance(value, (tuple, list)):
            for v in value:
                args += [flag, os.fspath(v) if isinstance(v, os.PathLike) else str(v)]
        else:
            args += [flag, os.fspath(value) if isinstance(value, os.PathLike) else str(value)]
    return args


class TextProgress:
    """A progress line on a stream (stderr by default), redrawn in place: what `progress=True`
    prints; works in a terminal and in a notebook without any extra package."""

    def __init__(self, stream=None, title="render"):
        self.stream = stream or sys.stderr
        self.title = title

    def __call__(self, spp, total, seconds):
        share = " %3.0f%%" % (100.0 * spp / total) if total else ""
        self.stream.write("\r%s: %d/%s spp%s %.1f s" % (self.title, spp, total or "?", share,
                                                         seconds))
        if total and spp >= total:
            self.stream.write("\n")
        self.stream.flush()


# The name a scene given as Python objects goes by in diagnostics and in the stats.
PYTHON_SCENE_NAME = "python-scene.json"


def _scene_source(scene):
    """(the CLI's scene argument, the scene text or None) for a path or a dict."""
    if isinstance(scene, dict):
        # One key or value a line, so that an error's line and column point at it.
        return PYTHON_SCENE_NAME, json.dumps(scene, indent=1)
    return os.fspath(scene), None


def render(scene, progress=None, **options):
    """Renders one camera frame of scene in this process: a path (any file `aperture render`
    reads) or a dict in the JSON edition's form ({"Materials": {...}, "Camera": {...},
    "Objects": [...]}, docs/scene-editions.md; its errors name python-scene.json:LINE:COL of
    the dict written one key a line, and mesh paths resolve against the working folder).

    options: `aperture render` flags as keywords (see the module's doc; `frame=N` picks the
    frame, default 0; `device=` the device, as --device). progress: None (quiet), True (a text
    line on stderr) or a callable progress(spp_done, spp_total, seconds) called after every
    batch. Ctrl-C stops the render after the batch that is running and raises
    KeyboardInterrupt; an exception from progress stops it the same way and is raised.

    Returns an aperture_tools.images.Image: rgb (H, W, 3), variance (or None), spp, attributes
    (the EXR header's), stats (the --stats JSON as a dict), notes (the info lines). Raises
    ValueError for a bad option (the CLI's message), SceneError (a ValueError) naming the
    scene's file, line and column, RuntimeError for a device failure.
    """
    if progress is True:
        progress = TextProgress()
    elif progress is False:
        progress = None
    name, text = _scene_source(scene)
    r = _ext.render(options_to_args(name, **options), progress, text)
    if r["device_fault"]:
        raise RuntimeError("%s; the render stopped after %d spp" % (r["device_fault"], r["spp"]))
    image = Image(r["image"], r["variance"], spp=r["spp"], attributes=r["metadata"],
                  stats=json.loads(r["stats_json"]))
    image.notes = list(r["notes"])
    return image


def check_options(scene, **options):
    """Raises ValueError where render(scene, **options) would be a usage error, without
    loading the scene or opening a device."""
    _ext.check_options(options_to_args(_scene_source(scene)[0], **options))


def list_devices():
    """The Vulkan devices as `aperture list-devices` prints them; `device=` takes an index or a
    part of a name."""
    return list(_ext.list_devices())
