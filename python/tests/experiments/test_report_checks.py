"""The report's reading aids: spp ticks at the budgets, time-axis labels that do not overlap
(laid out by headless Chromium), intervals on the equal-time and equal-error ratios from the
seeds, the one-line verdicts and the timer-noise flag."""
import os
import re
import subprocess

import matplotlib
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402

from .experiment_helpers import CLI, FAKE  # noqa: E402
from aperture_tools import browser  # noqa: E402
from aperture_tools.experiments import comparison_stats as cs  # noqa: E402
from aperture_tools.experiments import convergence_report, experiment_file  # noqa: E402
from aperture_tools.experiments.plot_ticks import budget_ticks, readable_log_ticks  # noqa: E402


def _rows(variant, c, seconds_per_spp, spps=(4, 16, 64), seeds=(0, 1, 2, 3), noise=0.0):
    """Rows of relMSE = c / spp per seed (seed s scaled by 1 + noise * (s - 1.5))."""
    out = []
    for s in seeds:
        for spp in spps:
            e = c / spp * (1.0 + noise * (s - 1.5))
            out.append({"scene": "s", "variant": variant, "budget_kind": "spp", "budget": spp, "seed": s,
                        "status": "ok", "spp": spp, "seconds": spp * seconds_per_spp, "rel_mse": e,
                        "mse": e, "smape": e, "pixel_pass_fraction": 1.0, "pixel_test_passed": True,
                        "nonfinite_samples": 0, "pixel_test_note": ""})
    return out


def _svg_labels(path):
    """The text matplotlib wrote as comments before each label's glyphs."""
    with open(path) as f:
        return re.findall(r"<!-- (.*?) -->", f.read())


def test_spp_axis_is_ticked_at_the_budgets(tmp_path):
    agg = convergence_report.aggregate(_rows("a", 1.0, 0.01))
    base = str(tmp_path / "spp")
    assert convergence_report.convergence_plot(agg, "s", ["a"], "rel_mse", "relMSE", "spp", base)
    labels = _svg_labels(base + ".svg")
    assert {"4", "16", "64"} <= set(labels)
    assert not any("10^{1}" in t or "10^1" in t for t in labels), labels
    fig, ax = plt.subplots()
    ax.set_xscale("log")
    budget_ticks(ax.xaxis, [2 ** k for k in range(13)], max_labels=7)
    assert len(ax.xaxis.get_major_locator()()) <= 7
    plt.close(fig)


def test_time_ticks_are_thinned_to_fit():
    fig, ax = plt.subplots()
    ax.set_xscale("log")
    for low, high in ((0.003, 40.0), (0.02, 0.05), (1e-4, 1e4)):
        readable_log_ticks(ax.xaxis, low, high)
        ticks = ax.xaxis.get_major_locator()()
        assert 2 <= len(ticks) <= 7, (low, high, ticks)
    plt.close(fig)


def _crowded_plot(path):
    """The defect the time plot had: every minor tick labelled on a narrow log range."""
    fig, ax = plt.subplots(figsize=(5.0, 3.6), dpi=100)
    ax.plot([0.011, 0.09], [1.0, 0.1])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_minor_formatter(ticker.LogFormatterSciNotation(labelOnlyBase=False,
                                                                minor_thresholds=(10, 10)))
    fig.savefig(path)
    plt.close(fig)


@pytest.mark.skipif(browser.find_chromium() is None or browser.websocket is None,
                    reason="chromium or python3-websocket is not installed (./quickstart.sh test installs them)")
def test_time_plot_labels_do_not_overlap_in_chromium(tmp_path):
    rows = _rows("a", 1.0, 0.0004) + _rows("b", 0.5, 0.0013, spps=(4, 16, 64, 256))
    agg = convergence_report.aggregate(rows)
    base = str(tmp_path / "time")
    assert convergence_report.convergence_plot(agg, "s", ["a", "b"], "rel_mse", "relMSE", "seconds", base)
    boxes = browser.tick_label_boxes(base + ".svg", screenshot=base + ".png")
    assert len(boxes) >= 2 and browser.overlapping_boxes(boxes) == [], boxes
    assert os.path.getsize(base + ".png") > 5000
    ys = browser.tick_label_boxes(base + ".svg", axis_id="matplotlib.axis_2")
    assert len(ys) >= 2 and browser.overlapping_boxes(ys) == [], ys
    # The check sees the defect it guards against.
    crowded = str(tmp_path / "crowded.svg")
    _crowded_plot(crowded)
    assert browser.overlapping_boxes(browser.tick_label_boxes(crowded))


def test_intervals_from_the_seeds():
    # b: half the error per sample at 1.5x the cost: 1.33x at equal time and equal error,
    # the same on every seed, so the interval has no width.
    rows = _rows("a", 1.0, 0.01) + _rows("b", 0.5, 0.015)
    iv = cs.equal_time_interval(rows, "s", "a", "b", 0.3, "rel_mse")
    assert iv["seeds"] == 4 and iv["ratio"] == pytest.approx(4 / 3)
    assert iv["low"] == pytest.approx(4 / 3) and iv["high"] == pytest.approx(4 / 3)
    ee = cs.equal_error_interval(rows, "s", "a", "b", 1.0 / 16, "rel_mse")
    assert ee["ratio"] == pytest.approx(4 / 3) and ee["seeds"] == 4
    # Seeds that disagree widen it around the same centre; one seed gives none.
    noisy = _rows("a", 1.0, 0.01) + _rows("b", 0.5, 0.015, noise=0.2)
    iv = cs.equal_time_interval(noisy, "s", "a", "b", 0.3, "rel_mse")
    assert iv["low"] < 4 / 3 < iv["high"] and iv["high"] / iv["low"] > 1.2
    one = cs.ratio_interval([2.0])
    assert one == {"ratio": 2.0, "low": None, "high": None, "seeds": 1}
    assert cs.ratio_interval([]) is None
    # The t interval of the mean log ratio: log 2 +- t(0.975, 2) * s / sqrt 3.
    iv = cs.ratio_interval([1.0, 2.0, 4.0])
    assert iv["ratio"] == pytest.approx(2.0)
    assert iv["low"] == pytest.approx(2.0 * 2.0 ** -(4.302653 / 3 ** 0.5), rel=1e-4)


def test_one_line_verdicts():
    win = {"ratio": 1.5, "low": 1.2, "high": 1.8, "seeds": 4}
    tie = {"ratio": 1.1, "low": 0.8, "high": 1.4, "seeds": 4}
    loss = {"ratio": 0.5, "low": 0.4, "high": 0.6, "seeds": 4}
    assert cs.verdict("b", "a", win, None).startswith("b beats a: 1.50x lower error at equal time")
    assert "95% interval 1.20-1.80x over 4 seeds" in cs.verdict("b", "a", win, None)
    assert cs.verdict("b", "a", tie, win).startswith("b and a are not told apart")
    assert "equal-error speed-up 1.50x (1.20-1.80x)" in cs.verdict("b", "a", tie, win)
    assert cs.verdict("b", "a", loss, None).startswith("b loses to a")
    assert "no interval" in cs.verdict("b", "a", {"ratio": 2.0, "low": None, "high": None, "seeds": 1}, None)
    assert "no verdict" in cs.verdict("b", "a", None, None)
    assert cs.verdict("b", "a", win, None, noisy_jobs=3).endswith("3 job(s) under 0.05 s: their times are timer noise")


def test_timer_noise_is_flagged():
    rows = _rows("a", 1.0, 0.001)  # 4 spp: 0.004 s, 16: 0.016 s, 64: 0.064 s
    noisy = cs.timer_noise_jobs(rows)
    assert {r["budget"] for r in noisy} == {4, 16} and len(noisy) == 8
    assert cs.timer_noise_jobs(rows, scene="other") == []


def test_report_carries_verdicts_intervals_and_the_noise_flag(fake_experiment):
    r = subprocess.run(CLI + ["run", fake_experiment, "--aperture", FAKE, "-q"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    page = os.path.join(experiment_file.load(fake_experiment).output, "report", "index.html")
    with open(page) as f:
        text = f.read()
    verdicts = re.findall(r'<ul class="verdicts"><li>(.*?)</li></ul>', text)
    assert len(verdicts) == 1 and verdicts[0].startswith("direct "), verdicts
    assert "timer noise" in text and "(timer noise)" in text  # the fake's 1 spp takes 2.5 ms
    assert re.search(r"<small>\d+\.\d\d&ndash;\d+\.\d\dx</small>", text)  # intervals (2 seeds)
