"""stack_runs: PFM runs -> mean + variance of the mean (EXR), the contract the stored
references (validation/references/stored_references_test.cpp) and aperture-compare read.

The PFM fixtures are written byte by byte: Debian 12's OpenImageIO (2.4.7) reads PFM but its
PNM writer does not write it (asked for x.pfm it writes an 8-bit P6 file). Writing them here
also pins the orientation independently of OpenImageIO: rows go to the file bottom to top, as
the format (and Mitsuba) stores them, and must come back top to bottom."""
import numpy as np
import OpenImageIO as oiio
import pytest

from aperture_tools import images
from aperture_tools.references import stack_runs

W, H = 3, 2


def write_pfm(path, rgb):
    """Test fixture: 'PF', width height, -1.0 (little endian), then the rows bottom to top."""
    rgb = np.asarray(rgb, dtype="<f4")
    header = b"PF\n%d %d\n-1.0\n" % (rgb.shape[1], rgb.shape[0])
    with open(path, "wb") as f:
        f.write(header + np.ascontiguousarray(rgb[::-1]).tobytes())


def three_runs():
    """Per pixel-channel the runs a, a, a + 3d: mean a + d, sum of squared deviations 6 d^2,
    so the variance of the mean, 6 d^2 / (3 * 2), is d^2 exactly; every value is dyadic, hence
    exact in float32 and in half. a and d differ per pixel and channel (a flip or a channel
    swap changes the result)."""
    idx = np.arange(H * W * 3, dtype=np.float64).reshape(H, W, 3)
    a = 0.5 * idx
    d = 0.125 * (1.0 + idx % 5)
    return [a, a, a + 3.0 * d], a + d, d * d


@pytest.fixture
def run_files(tmp_path):
    runs, mean, var = three_runs()
    paths = []
    for i, r in enumerate(runs):
        paths.append(str(tmp_path / ("run%d.pfm" % i)))
        write_pfm(paths[-1], r)
    return paths, mean, var


def read_raw(path):
    inp = oiio.ImageInput.open(str(path))
    spec = inp.spec()
    inp.close()
    return spec


@pytest.mark.parametrize("half", [False, True])
def test_three_runs_give_the_exact_mean_variance_and_metadata(tmp_path, run_files, half):
    paths, mean, var = run_files
    out = str(tmp_path / "stack.exr")
    argv = [out] + paths + ["--meta", "reference:tool=Mitsuba 3.9.1", "--meta", "reference:command=a=b c"]
    assert stack_runs.main(argv + (["--half"] if half else [])) == 0
    img = images.read_exr(out)
    assert (img.width, img.height) == (W, H)
    assert np.array_equal(img.rgb, mean)
    assert np.array_equal(img.variance, var)
    assert img.spp == 3.0
    assert img.attributes["aperture:spp"] == "3"
    assert img.attributes["reference:runs"] == "3"
    assert img.attributes["reference:tool"] == "Mitsuba 3.9.1"
    assert img.attributes["reference:command"] == "a=b c"  # split at the first '='
    spec = read_raw(out)
    assert spec.format == oiio.TypeDesc("half" if half else "float")
    assert spec.get_string_attribute("compression") == "zip"
    assert sorted(spec.channelnames) == sorted(["R", "G", "B", "variance.R", "variance.G", "variance.B"])


def test_pfm_rows_are_read_top_to_bottom(tmp_path):
    """PFM stores rows bottom to top. A 1x2 fixture written byte by byte (header, then the
    bottom row 1.0, then the top row 2.0, little endian) must read with 2.0 in row 0, as
    Mitsuba's PFMs did through the C++ reader this module replaced."""
    path = tmp_path / "two_rows.pfm"
    path.write_bytes(b"PF\n1 2\n-1.0\n" + np.array([1, 1, 1, 2, 2, 2], "<f4").tobytes())
    rgb = images.read_pfm(str(path)).rgb
    assert rgb.shape == (2, 1, 3)
    assert np.array_equal(rgb[:, 0, 0], [2.0, 1.0])


def test_a_whole_pfm_reads_back_with_every_pixel_in_place(tmp_path):
    runs, _, _ = three_runs()
    path = tmp_path / "r.pfm"
    write_pfm(path, runs[2])
    assert np.array_equal(images.read_pfm(str(path)).rgb, runs[2].astype(np.float32))


def test_runs_of_different_sizes_are_an_error_naming_the_file(tmp_path, run_files, capsys):
    paths, _, _ = run_files
    odd = str(tmp_path / "odd.pfm")
    write_pfm(odd, np.zeros((H + 1, W, 3)))
    assert stack_runs.main([str(tmp_path / "x.exr"), paths[0], odd]) == 1
    assert "odd.pfm: size differs" in capsys.readouterr().err
    assert not (tmp_path / "x.exr").exists()


def test_one_run_has_no_variance_and_meta_needs_an_equals_sign(tmp_path, run_files):
    paths, _, _ = run_files
    with pytest.raises(SystemExit) as e:
        stack_runs.main([str(tmp_path / "x.exr"), paths[0]])
    assert e.value.code == 2
    with pytest.raises(SystemExit) as e:
        stack_runs.main([str(tmp_path / "x.exr")] + paths + ["--meta", "novalue"])
    assert e.value.code == 2


def test_non_finite_runs_are_refused(tmp_path, run_files, capsys):
    paths, _, _ = run_files
    bad = str(tmp_path / "bad.pfm")
    rgb = np.zeros((H, W, 3))
    rgb[1, 2, 0] = np.inf
    write_pfm(bad, rgb)
    assert stack_runs.main([str(tmp_path / "x.exr"), paths[0], bad]) == 1
    assert "1 non-finite values" in capsys.readouterr().err
