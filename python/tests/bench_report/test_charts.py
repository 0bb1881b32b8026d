"""The chart layouts (matplotlib, SVG text): what they draw is in the SVG as text, the output is
byte-stable, and log axes, whiskers and the reference line come out where asked."""
import xml.etree.ElementTree as ET

from aperture_tools.bench_report import charts

SVG = "{http://www.w3.org/2000/svg}"


def texts(svg):
    return [t.text for t in ET.fromstring(svg).iter(SVG + "text")]


def test_line_chart_draws_title_labels_legend_and_log_ticks():
    series = [("closed", [(1, 1e9), (2, 5e8), (4, 2.5e8)], None), ("open", [(1, 2e9), (4, 1e9)], "5,3")]
    svg = charts.line_chart("Samples/s vs depth - GPU, 2027-01-01", "sub one\nsub two", "depth", "samples/s",
                            series, xbase=2, xticks_at=[1, 2, 4])
    t = texts(svg)
    for expected in ("Samples/s vs depth - GPU, 2027-01-01", "sub one", "sub two", "depth", "samples/s",
                     "closed", "open", "1", "2", "4", "1G", "500M"):
        assert any(expected == x or (x and expected in x.split("\n")) for x in t), expected
    assert "stroke-dasharray" in svg  # the dashed series
    assert svg == charts.line_chart("Samples/s vs depth - GPU, 2027-01-01", "sub one\nsub two", "depth",
                                    "samples/s", series, xbase=2, xticks_at=[1, 2, 4])


def test_line_chart_with_scatter_points():
    svg = charts.line_chart("t", "", "s", "relMSE", [("a", [(0.1, 0.1), (1.0, 0.01)], None)],
                            scatter={"a": [(0.09, 0.11), (1.1, 0.009)]})
    assert "0.1" in texts(svg) and "0.01" in texts(svg)


def test_bar_chart_values_whiskers_and_reference_line():
    groups = [("scene a\ndepth 8", {"scan": (2.5, None, None), "none": (1.5, 1.2, 1.9)}),
              ("scene b\ndepth 8", {"scan": (0.5, None, None)})]
    svg = charts.bar_chart("Wavefront vs megakernel", "relative", "ratio", groups, ["scan", "none"],
                           ref=(1.0, "megakernel = 1"), xlabel="scene", value_fmt=lambda v: f"{v:.2f}x")
    t = texts(svg)
    for expected in ("2.50x", "1.50x", "0.50x", "megakernel = 1", "scan", "none", "scene", "ratio"):
        assert expected in t, expected
    assert any(x and "scene a" in x for x in t)
    assert svg.count("stroke-dasharray") >= 1


def test_bar_chart_without_legend_and_many_values_unlabelled():
    groups = [(f"k{i}", {"samples/s": (float(i + 1) * 1e9, None, None)}) for i in range(30)]
    svg = charts.bar_chart("many", "", "samples/s", groups, ["samples/s"], legend=False)
    t = texts(svg)
    assert "k29" in t and "30.00 G" not in t and "samples/s" in t  # axis label, no legend entry needed


def test_tick_labels():
    assert [charts.tick_label(v) for v in (0, 2.5e9, 5e8, 1000, 0.5, 0.01, 0.002)] == \
        ["0", "2.5G", "500M", "1k", "0.5", "0.01", "2e-3"]
