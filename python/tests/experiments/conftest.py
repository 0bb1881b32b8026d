import os
import sys
import textwrap

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
EXP = os.path.dirname(HERE)
ROOT = os.path.dirname(os.path.dirname(EXP))
sys.path.insert(0, EXP)

FAKE = os.path.join(HERE, "fake_aperture.py")
SCRIPT = os.path.join(EXP, "aperture_experiment.py")


def write_experiment(dir_, body):
    """Writes dir_/exp.toml with body (dedented) and a dummy scene file; returns the path."""
    scene = os.path.join(dir_, "scene.txt")
    with open(scene, "w") as f:
        f.write("// a fake scene for the fake renderer\n")
    path = os.path.join(dir_, "exp.toml")
    with open(path, "w") as f:
        f.write(textwrap.dedent(body))
    return path


FAKE_EXPERIMENT = """
    name = "fake"
    output = "results"

    [[scene]]
    name = "box"
    file = "scene.txt"
    reference = { spp = 4096 }

    [variant.path]
    integrator = "path"

    [variant.direct]
    integrator = "direct"

    [budget]
    spp = [1, 4, 16, 64]
    seeds = [0, 1]
"""


@pytest.fixture
def fake_experiment(tmp_path):
    return write_experiment(str(tmp_path), FAKE_EXPERIMENT)


def aperture_binary():
    b = os.environ.get("APERTURE_BINARY")
    if b and os.path.exists(b):
        return b
    for build in ("build-exp", "build"):
        p = os.path.join(ROOT, build, "tracer", "cli", "aperture")
        if os.path.exists(p):
            return p
    return None
