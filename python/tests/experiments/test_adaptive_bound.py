"""aperture_tools.experiments.adaptive_bound: the relMSE gain an exact allocation by variance
could reach, on images whose answer is known."""
import numpy as np
import pytest

from aperture_tools.experiments import adaptive_bound


def test_relative_variance_is_per_sample_and_summed_over_channels():
    rgb = np.ones((2, 2, 3))
    var = np.full((2, 2, 3), 0.01)  # of the mean of 100 samples: 1 per sample
    a = adaptive_bound.relative_variance(rgb, var, 100)
    assert a == pytest.approx(np.full((2, 2), 3 / 1.01))


def test_uniform_variance_gains_nothing():
    assert adaptive_bound.gain(np.full((8, 8), 5.0)) == pytest.approx(1.0)


def test_half_the_pixels_noiseless_gains_two():
    # mean(a) = 2, mean(sqrt(a)) = 1: uniform is 2 / n, the best is 1 / n.
    a = np.zeros((4, 4))
    a[:, 2:] = 4.0
    assert adaptive_bound.gain(a) == pytest.approx(2.0)
    assert adaptive_bound.gain(a, 2) == pytest.approx(2.0)  # tiles of 2 keep the halves apart
    assert adaptive_bound.largest_count(a) == pytest.approx(2.0)  # all to the noisy half


def test_tiles_that_average_the_contrast_away_gain_nothing():
    a = np.zeros((4, 4))
    a[::2, ::2] = a[1::2, 1::2] = 4.0  # a checkerboard: every 2x2 tile has mean 2
    assert adaptive_bound.gain(a, 1) == pytest.approx(2.0)
    assert adaptive_bound.gain(a, 2) == pytest.approx(1.0)
