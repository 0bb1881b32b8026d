"""The report in headless Chromium (Debian's chromium, driven over the DevTools protocol by
aperture_tools.browser): it loads without console errors or failed loads, every image and plot
decodes, and the slider and flip widgets work. A broken copy of the page proves the check can fail."""
import os
import shutil
import subprocess

import pytest

from .experiment_helpers import CLI, FAKE, FAKE_EXPERIMENT, write_experiment
from aperture_tools.experiments import experiment_file
from aperture_tools import browser

pytest.importorskip("websocket", reason="python3-websocket is not installed (apt-get install python3-websocket; "
                                       "./quickstart.sh test installs it)")
pytestmark = pytest.mark.skipif(browser.find_chromium() is None,
                                reason="chromium is not installed (apt-get install chromium; ./quickstart.sh test "
                                       "installs it)")


@pytest.fixture(scope="module")
def report_page(tmp_path_factory):
    d = str(tmp_path_factory.mktemp("headless"))
    exp = write_experiment(d, FAKE_EXPERIMENT)
    r = subprocess.run(CLI + ["run", exp, "--aperture", FAKE, "-q"], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return os.path.join(experiment_file.load(exp).output, "report", "index.html")


def test_report_loads_clean_with_images_and_plots(report_page):
    s = browser.check_page(report_page, screenshot=report_page + ".png")
    assert s["errors"] == []
    assert s["ready"] == "1"
    assert s["images"] >= 10 and s["decoded"] == s["images"], s["broken"]
    assert s["plots"] == 6  # relMSE, MSE, SMAPE against spp and against seconds
    assert s["sliders"] == 2 and s["h2"] == 1 and s["tables"] >= 3
    assert s["interaction"] == {"slider": "204.8px", "flip": "ref"}
    assert s["ok"]
    assert os.path.getsize(report_page + ".png") > 10000


def test_check_detects_errors_and_broken_images(report_page, tmp_path):
    rep = os.path.dirname(report_page)
    broken_dir = str(tmp_path / "report")
    shutil.copytree(rep, broken_dir)
    page = os.path.join(broken_dir, "index.html")
    with open(page) as f:
        text = f.read()
    text = text.replace("plots/box_rel_mse_vs_spp.svg", "plots/missing.svg", 1)
    text = text.replace("</body>", "<script>console.error('boom'); undefinedFunction();</script></body>")
    with open(page, "w") as f:
        f.write(text)
    s = browser.check_page(page)
    assert not s["ok"]
    assert s["decoded"] == s["images"] - 1 and any("missing.svg" in b for b in s["broken"])
    assert any("boom" in e for e in s["errors"])
    assert any("undefinedFunction" in e for e in s["errors"])
