"""Helpers shared by the tests: the binaries CTest passes in the environment, tools on PATH."""
import os
import shutil

import pytest

from aperture_tools import PYTHON_ROOT, REPOSITORY_ROOT


def built(name, env):
    """$env (CTest sets it to the target's file), else a build tree at the repository root."""
    path = os.environ.get(env)
    if path and os.path.exists(path):
        return path
    for sub in ("", "tracer/cli", "apps", "validation", "converters"):
        candidate = os.path.join(REPOSITORY_ROOT, "build", sub, name)
        if os.path.exists(candidate):
            return candidate
    return None


def require_tool(name, package):
    """Skips the calling test, naming the Debian package, when `name` is not on PATH."""
    if shutil.which(name) is None:
        pytest.skip("%s is not installed (apt-get install %s; ./quickstart.sh test installs it)" % (name, package))


def package_env(**extra):
    """The environment for a child process that runs the package (python3 -m aperture_tools...)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = PYTHON_ROOT + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    env.update({k: str(v) for k, v in extra.items()})
    return env
