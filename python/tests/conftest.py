"""Fixtures shared by every Python test: the binaries CTest passes in the environment."""
import os

import pytest

from .support import built, package_env


@pytest.fixture(scope="session")
def aperture_binary():
    path = built("aperture", "APERTURE_BINARY")
    if path is None:
        pytest.skip("the aperture binary is not built (build it, or set APERTURE_BINARY)")
    return path


@pytest.fixture(scope="session")
def aperture_compare_binary():
    path = built("aperture-compare", "APERTURE_COMPARE")
    if path is None:
        pytest.skip("aperture-compare is not built (build it, or set APERTURE_COMPARE)")
    return path


@pytest.fixture(scope="session", autouse=True)
def _children_run_this_package():
    """Children (the CLI, the stand-in renderer) import aperture_tools from this checkout, also
    when pytest was started without PYTHONPATH (it finds the package from pyproject.toml)."""
    saved = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = package_env()["PYTHONPATH"]
    yield
    if saved is None:
        os.environ.pop("PYTHONPATH", None)
    else:
        os.environ["PYTHONPATH"] = saved
