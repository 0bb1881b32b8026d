"""The report: aggregation, equal-time and equal-error numbers on synthetic curves, and the
files a report from a fake-renderer run references."""
import html.parser
import os
import subprocess

import pytest

from .experiment_helpers import CLI, FAKE
from aperture_tools.experiments import experiment_file
from aperture_tools.experiments import convergence_report


def _rows(variant, c, seconds_per_spp, spps=(1, 4, 16, 64), seeds=(0,), kind="spp"):
    """Rows of an ideal Monte Carlo curve: relMSE = c / spp, seconds = spp x rate."""
    out = []
    for s in seeds:
        for spp in spps:
            e = c / spp * (1.0 + 0.1 * s)
            out.append({"scene": "s", "variant": variant, "budget_kind": kind, "budget": spp, "seed": s,
                        "status": "ok", "spp": spp, "seconds": spp * seconds_per_spp, "rel_mse": e, "mse": e / 2,
                        "smape": e / 3, "pixel_pass_fraction": 1.0, "pixel_test_passed": True,
                        "nonfinite_samples": 0})
    return out


def test_aggregate_means_over_seeds():
    agg = convergence_report.aggregate(_rows("a", 1.0, 0.01, seeds=(0, 1)) + [{"status": "failed", "rel_mse": ""}])
    assert len(agg) == 4
    g = next(a for a in agg if a["budget"] == 4)
    assert g["seeds"] == 2 and g["rel_mse"] == pytest.approx((0.25 + 0.275) / 2)
    # Standard error: sample std (0.025 / sqrt 2) over sqrt(2 seeds).
    assert g["rel_mse_se"] == pytest.approx(0.025 / 2)


def test_equal_error_and_equal_time_on_power_laws():
    # Variant b has half the error per sample and costs 1.5x per sample: at equal error it
    # needs half the samples, so 0.75x the time (a 1.33x speed-up); at equal time it has
    # 1/1.5 the samples, so error 0.5 x 1.5 = 0.75x (a 1.33x improvement).
    agg = convergence_report.aggregate(_rows("a", 1.0, 0.01) + _rows("b", 0.5, 0.015))
    ee = convergence_report.equal_error_table(agg, "s", ["a", "b"], "a")
    assert [round(t, 6) for t, _ in ee] == [1.0, 0.25, 0.0625, 0.015625]
    target, cells = ee[2]  # the error a reaches at 16 spp
    assert cells["a"][0] == (pytest.approx(0.16), True) and cells["a"][1][0] == pytest.approx(16)
    assert cells["b"][1][0] == pytest.approx(8) and cells["b"][0][0] == pytest.approx(0.12)
    # b already reaches a's 1-spp error at its first budget: an upper bound.
    assert ee[0][1]["b"][1] == (1.0, False)
    # a's smallest error is below b's range only if b never gets there: it does (b at 64 spp).
    et = convergence_report.equal_time_table(agg, "s", ["a", "b"], "a")
    assert len(et) == 3
    for t, cells, source in et:
        assert source == "interpolated"
        assert cells["b"][0] / cells["a"][0] == pytest.approx(0.75, rel=1e-6)
        assert cells["a"][1] == pytest.approx(t / 0.01)
    # With time budgets the table reads those jobs.
    agg2 = convergence_report.aggregate(_rows("a", 1.0, 0.01, spps=(0.5, 1.0), kind="seconds"))
    et2 = convergence_report.equal_time_table(agg2, "s", ["a"], "a", time_budgets=[0.5, 1.0, 2.0])
    assert [c["a"][0] for _, c, _ in et2] == [2.0, 1.0, None]


def test_loglog_helpers():
    import numpy as np
    xs, ys = np.array([1.0, 100.0]), np.array([1.0, 0.01])
    assert convergence_report.loglog_interp(xs, ys, 10.0) == pytest.approx(0.1)
    assert convergence_report.loglog_interp(xs, ys, 1000.0) is None
    assert convergence_report.first_crossing(xs, ys, 0.1)[0] == pytest.approx(10.0)
    assert convergence_report.first_crossing(xs, ys, 0.001) is None
    # A biased variant that plateaus never reaches the target.
    assert convergence_report.first_crossing(np.array([1.0, 10.0, 100.0]), np.array([1.0, 0.5, 0.5]), 0.1) is None


class _Refs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs, self.tags = [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.tags.append(tag)
        for k in ("src", "href"):
            if a.get(k):
                self.refs.append(a[k])


def test_report_files_from_a_fake_run(fake_experiment):
    r = subprocess.run(CLI + ["run", fake_experiment, "--aperture", FAKE, "-q"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    e = experiment_file.load(fake_experiment)
    rep = os.path.join(e.output, "report")
    page = os.path.join(rep, "index.html")
    with open(page) as f:
        text = f.read()
    p = _Refs()
    p.feed(text)
    assert p.refs
    for ref in p.refs:
        assert not ref.startswith(("/", "http:", "https:", "file:")), ref  # relative: no server
        assert os.path.exists(os.path.normpath(os.path.join(rep, ref))), ref
    for metric in ("rel_mse", "mse", "smape"):
        for x in ("spp", "seconds"):
            for ext in ("png", "svg"):
                assert os.path.getsize(os.path.join(rep, "plots", "box_%s_vs_%s.%s" % (metric, x, ext))) > 1000
    assert "plots/box_rel_mse_vs_spp.svg" in p.refs and "plots/box_rel_mse_vs_seconds.svg" in p.refs
    assert "Equal time" in text and "Equal error" in text
    assert text.count('type="range"') == 2 and text.count("flip(this)") == 2
    assert sum(1 for ref in p.refs if ref.endswith("__relse.png")) == 2
    # Every variant has its image at the largest budget.
    for v in ("path", "direct"):
        assert any(("__%s__spp64__seed0__" % v) in ref for ref in p.refs), v
    # --embed inlines every image: the page stands alone.
    r = subprocess.run(CLI + ["report", fake_experiment, "--embed", "-q"], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    with open(page) as f:
        p = _Refs()
        p.feed(f.read())
    srcs = [ref for ref in p.refs if not ref.endswith((".csv", ".json", ".png"))]
    assert srcs and all(s.startswith("data:image/") for s in srcs)
