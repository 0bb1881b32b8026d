"""images.py: EXR and PNG through OpenImageIO, written and read back exactly."""
import numpy as np
import OpenImageIO as oiio
import pytest

from aperture_tools import images


def test_exr_round_trip_keeps_radiance_variance_and_attributes(tmp_path):
    rng = np.random.default_rng(1)
    rgb = rng.uniform(0.0, 4.0, (5, 7, 3)).astype(np.float32)
    var = rng.uniform(0.0, 0.1, (5, 7, 3)).astype(np.float32)
    path = str(tmp_path / "a.exr")
    images.write_exr(path, rgb, var, {"aperture:spp": 64, "aperture:seed": 3})
    img = images.read_exr(path)
    assert (img.width, img.height) == (7, 5)
    assert np.array_equal(img.rgb, rgb.astype(np.float64))
    assert np.array_equal(img.variance, var.astype(np.float64))
    assert img.spp == 64.0 and img.attributes["aperture:seed"] == "3"


def test_half_float_exr_without_variance_is_read_as_exact(tmp_path):
    """POV-Ray's +FE output: half-float R, G, B and no variance layer."""
    rgb = np.array([[[0.5, 1.0, 2.0], [0.25, 0.0, 8.0]]], dtype=np.float32)
    path = str(tmp_path / "pov.exr")
    out = oiio.ImageOutput.create(path)
    assert out.open(path, oiio.ImageSpec(2, 1, 3, "half"))
    out.write_image(rgb)
    out.close()
    img = images.read_exr(path)
    assert np.array_equal(img.rgb, rgb.astype(np.float64))  # all exact in half
    assert img.variance is None and img.spp == 0.0


def test_unreadable_exr_names_the_file(tmp_path):
    path = tmp_path / "bad.exr"
    path.write_bytes(b"not an exr")
    with pytest.raises(RuntimeError, match="bad.exr"):
        images.read_exr(str(path))


def test_srgb8_is_the_exact_srgb_curve_clamped():
    lin = np.array([[[0.0, 0.0031308, 0.5], [1.0, 2.0, np.nan]]])
    assert images.srgb8(lin).tolist() == [[[0, 10, 188], [255, 255, 0]]]
    assert images.srgb8(lin, exposure=0.5)[0, 1, 1] == 255 and images.srgb8(lin, exposure=0.5)[0, 1, 0] == 188


def test_png_round_trip_and_no_temporary_left(tmp_path):
    rgb8 = np.arange(4 * 6 * 3, dtype=np.uint8).reshape(4, 6, 3)
    path = str(tmp_path / "a.png")
    images.write_png(path, rgb8)
    assert np.array_equal(images.read_png(path), rgb8)
    assert [p.name for p in tmp_path.iterdir()] == ["a.png"]


def test_box_downsample_is_the_mean_of_each_box():
    img = np.arange(4 * 4 * 3, dtype=np.float64).reshape(4, 4, 3)
    small = images.box_downsample(img, 2)
    assert small.shape == (2, 2, 3)
    assert small[0, 0].tolist() == img[:2, :2].mean(axis=(0, 1)).tolist()
    assert images.box_downsample(img, 1) is img
