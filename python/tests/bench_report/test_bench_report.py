"""The bench report end to end on a small synthetic results folder (fixtures.py): exit status,
tables with the values the fixture was built to give, charts, cut-off Google Benchmark JSON,
determinism, --doc, and bad input named by file and line."""
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from . import fixtures

SVG = "{http://www.w3.org/2000/svg}"


def run_report(*args):
    return subprocess.run([sys.executable, "-m", "aperture_tools.bench_report", *args], capture_output=True,
                          text=True, timeout=120)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    root = str(tmp_path_factory.mktemp("results"))
    fixtures.write_results(root)
    out = os.path.join(root, "..", "out-" + os.path.basename(root))
    result = run_report(root, "-o", out)
    assert result.returncode == 0, result.stderr
    return {"root": root, "out": out, "md": read(os.path.join(out, "report.md")), "result": result}


def row(md, start):
    return next(line for line in md.splitlines() if line.startswith(start))


def test_every_table_and_chart_is_written(report):
    run = fixtures.RUN
    for fid in ("runs", f"{run}/throughput", f"{run}/time_error", f"{run}/megakernel/depth",
                f"{run}/wavefront/wavefront", "lavapipe_2027-01-02_pairs/pairs"):
        assert f"[{fid}]" in report["md"], fid
    assert sorted(n for n in os.listdir(report["out"]) if n.endswith(".svg")) == sorted([
        f"{run}-throughput.svg", f"{run}-time_error.svg", f"{run}-megakernel-depth.svg",
        f"{run}-wavefront-wavefront.svg", "lavapipe_2027-01-02_pairs-pairs.svg"])


def test_runs_index_names_device_date_commit_and_unparsed_files(report):
    line = row(report["md"], f"| `{fixtures.RUN}` |")
    assert "Test GPU, driver 1.0" in line and "2027-01-01" in line and "1234abcd" in line
    assert "`log.txt`" in line and "`README.md`" in line


def test_throughput_medians_and_ratio(report):
    assert "| **2.200 G** |" in row(report["md"], "| `scenes/box.txt` | 64x64 | 8 | baked none |")
    assert "| 2.00x |" in row(report["md"], "| `scenes/box.txt` | 64x64 | 8 | baked none |")
    assert "| **1.100 G** |" in row(report["md"], "| `scenes/box.txt` | 64x64 | 8 | generic |")


def test_time_to_error_interpolated_in_log_log(report):
    mega = row(report["md"], "| megakernel-generic |")
    scan = row(report["md"], "| wavefront-scan |")
    assert mega.startswith("| megakernel-generic | 0.10 | 1.0 | 1.00x |"), mega
    assert scan.startswith("| wavefront-scan | 0.20 | 2.0 | 2.00x |"), scan


def test_wavefront_against_the_megakernel(report):
    line = row(report["md"], "| sample_closed | 8 | scan |")
    assert "| 2.50x |" in line and "| 25.0% |" in line


def test_pairs_medians(report):
    assert "| **110.0 k** |" in row(report["md"], "| mega | 3 |")
    assert "| 2.00x |" in row(report["md"], "| scan | 3 |")


def test_charts_are_svg_titled_with_device_and_date(report):
    for name in sorted(os.listdir(report["out"])):
        if not name.endswith(".svg"):
            continue
        root = ET.parse(os.path.join(report["out"], name)).getroot()
        title = root.find(".//{http://purl.org/dc/elements/1.1/}title")
        assert title is not None and re.search(r"2027-01-0[12]", title.text), name
        texts = " ".join(t.text or "" for t in root.iter(SVG + "text"))
        assert title.text in texts, name  # the title is drawn as text, not paths
    depth = ET.parse(os.path.join(report["out"], f"{fixtures.RUN}-megakernel-depth.svg")).getroot()
    texts = [t.text for t in depth.iter(SVG + "text")]
    assert "generic, sample_closed" in texts and "baked, sample_closed" in texts


def test_same_input_same_bytes(report, tmp_path):
    again = str(tmp_path / "again")
    assert run_report(report["root"], "-o", again).returncode == 0
    assert sorted(os.listdir(again)) == sorted(os.listdir(report["out"]))
    for name in os.listdir(again):
        with open(os.path.join(again, name), "rb") as a, open(os.path.join(report["out"], name), "rb") as b:
            assert a.read() == b.read(), name


def test_cut_off_benchmark_json_is_read_to_its_last_whole_entry(tmp_path):
    run = fixtures.write_results(str(tmp_path))
    text = fixtures.megakernel_json()
    starts = [m.start() for m in re.finditer(r"^    \{$", text, re.M)]
    with open(os.path.join(run, "megakernel.json"), "w") as f:
        f.write(text[:starts[2] + 40])  # inside the third entry
    result = run_report(str(tmp_path), "-o", str(tmp_path / "out"))
    assert result.returncode == 0, result.stderr
    md = read(str(tmp_path / "out" / "report.md"))
    assert "megakernel.json` is cut off (no closing `]}`): 2 whole entries recovered" in md
    assert "megakernel.json: cut off; recovered 2 whole entries" in result.stderr
    assert "complete, 2 entries" in md  # wavefront.json


def test_doc_blocks_are_refilled(report, tmp_path):
    doc = str(tmp_path / "doc.md")
    with open(doc, "w", encoding="utf-8") as f:
        f.write(f"# prose\n<!-- BEGIN report:{fixtures.RUN}/throughput -->\nstale\n<!-- END report -->\nkept\n")
    result = run_report(report["root"], "-o", str(tmp_path / "charts"), "--doc", doc)
    assert result.returncode == 0, result.stderr
    text = read(doc)
    assert "stale" not in text and "| baked none |" in text
    assert f"](charts/{fixtures.RUN}-throughput.svg)" in text
    assert text.startswith("# prose\n") and text.endswith("<!-- END report -->\nkept\n")
    with open(doc, "w", encoding="utf-8") as f:
        f.write("x\n<!-- BEGIN report:nosuch/run -->\n<!-- END report -->\n")
    result = run_report(report["root"], "-o", str(tmp_path / "charts"), "--doc", doc)
    assert result.returncode == 1 and "doc.md:2: no fragment nosuch/run" in result.stderr


def _expect_error(root, name, pattern):
    result = run_report(root, "-o", os.path.join(root, "out"))
    assert result.returncode == 1, result.stdout + result.stderr
    assert name in result.stderr and re.search(pattern, result.stderr), result.stderr
    assert not os.path.exists(os.path.join(root, "out", "report.md"))


def test_malformed_jsonl_line(tmp_path):
    run = fixtures.write_results(str(tmp_path))
    path = os.path.join(run, "throughput.jsonl")
    lines = read(path).splitlines(True)
    lines[1] = lines[1][:40] + "\n"
    with open(path, "w") as f:
        f.writelines(lines)
    _expect_error(str(tmp_path), "throughput.jsonl", r"throughput\.jsonl:2: not valid JSON")


def test_malformed_csv_line(tmp_path):
    run = fixtures.write_results(str(tmp_path))
    path = os.path.join(run, "time_error.csv")
    with open(path, "a") as f:
        f.write("wavefront-scan,4096,fast,0.1\n")
    lines = read(path).count("\n")
    _expect_error(str(tmp_path), "time_error.csv", rf"time_error\.csv:{lines}: spp must be an integer, seconds")


def test_corrupt_benchmark_json(tmp_path):
    run = fixtures.write_results(str(tmp_path))
    text = fixtures.wavefront_json()
    cut = text.index('"run_type"')
    with open(os.path.join(run, "wavefront.json"), "w") as f:
        f.write(text[:cut] + "@@" + text[cut:])
    _expect_error(str(tmp_path), "wavefront.json", r"wavefront\.json:\d+:\d+: not valid Google Benchmark JSON")


def test_records_of_another_kind_are_listed_as_not_parsed(tmp_path):
    # A render's --stats file and a CSV with another header (a sampler table) sit beside the
    # benchmarks in a device run's folder: listed in the runs index, not read as results.
    run = fixtures.write_results(str(tmp_path))
    with open(os.path.join(run, "stats.json"), "w") as f:
        f.write('{"samples_per_second": 1}\n')
    with open(os.path.join(run, "samplers.csv"), "w") as f:
        f.write("sampler,light,spp,seconds,rel_mse\nsobol,area,16,0.1,0.2\n")
    result = run_report(str(tmp_path), "-o", str(tmp_path / "out"))
    assert result.returncode == 0, result.stderr
    line = row(read(str(tmp_path / "out" / "report.md")), f"| `{fixtures.RUN}` |")
    assert "`stats.json`" in line and "`samplers.csv`" in line, line


def test_benchmark_json_without_its_array_is_an_error(tmp_path):
    run = fixtures.write_results(str(tmp_path))
    with open(os.path.join(run, "stats.json"), "w") as f:
        f.write('{"context": {}, "benchmarks": 3}\n')
    _expect_error(str(tmp_path), "stats.json", r"no top-level \"benchmarks\" array")


def test_two_files_of_one_kind_in_a_run_keep_their_own_ids(tmp_path):
    run = fixtures.write_results(str(tmp_path))
    with open(os.path.join(run, "again.jsonl"), "w") as f:
        f.write(read(os.path.join(run, "throughput.jsonl")))
    result = run_report(str(tmp_path), "-o", str(tmp_path / "out"))
    assert result.returncode == 0, result.stderr
    md = read(str(tmp_path / "out" / "report.md"))
    assert f"[{fixtures.RUN}/throughput]" in md and f"[{fixtures.RUN}/again/throughput]" in md
    assert os.path.isfile(str(tmp_path / "out" / f"{fixtures.RUN}-again-throughput.svg"))


def test_no_result_files_is_an_error(tmp_path):
    result = run_report(str(tmp_path), "-o", str(tmp_path / "out"))
    assert result.returncode == 1 and "no result files found" in result.stderr
