import pytest

from .experiment_helpers import FAKE_EXPERIMENT, write_experiment


@pytest.fixture
def fake_experiment(tmp_path):
    return write_experiment(str(tmp_path), FAKE_EXPERIMENT)
