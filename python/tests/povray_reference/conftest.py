import pytest

from ..support import require_tool


@pytest.fixture(autouse=True)
def _needs_povray():
    require_tool("povray", "povray")
