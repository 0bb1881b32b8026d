"""What the experiment tests share: the stand-in renderer, the command line, experiment files."""
import os
import sys
import textwrap

from aperture_tools import REPOSITORY_ROOT as ROOT

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(ROOT, "validation", "experiments", "examples")
FAKE = os.path.join(HERE, "fake_aperture.py")
# `aperture experiment` without the binary's dispatch (the tests of the dispatch use the binary).
CLI = [sys.executable, "-m", "aperture_tools.experiments"]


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
