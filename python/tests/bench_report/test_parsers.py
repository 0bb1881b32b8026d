"""The bench report's parsers and helpers on small inputs: cut-off Google Benchmark JSON, medians
of repetitions, log-log interpolation, number formatting, errors naming file and line, runs."""
import json
import os
import re

import pytest

from aperture_tools.bench_report import analyse_gbench, analyse_time_error, discovery, formatting, parsers

from . import fixtures


def test_gbench_cut_inside_an_entry():
    text = fixtures.megakernel_json()
    starts = [m.start() for m in re.finditer(r"^    \{$", text, re.M)]
    assert len(starts) == 6
    for cut_at in (starts[3] + 30, starts[3] + 2, starts[3] + text[starts[3]:].index('"name": "') + 12):
        parsed = parsers.parse_gbench("m.json", text[:cut_at])
        assert parsed["truncated"] and parsed["recovered"] == 3
    parsed = parsers.parse_gbench("m.json", text[:starts[0]])
    assert parsed["recovered"] == 0 and parsed["context"]["device"] == fixtures.DEVICE


def test_gbench_whole_file():
    parsed = parsers.parse_gbench("x.json", json.dumps({"context": {"date": "2027-01-01T00:00:00"},
                                                        "benchmarks": [{"name": "BM_X"}]}))
    assert (parsed["truncated"], parsed["recovered"]) == (False, 1)


def test_gbench_cut_in_the_context_is_an_error():
    with pytest.raises(formatting.InputError, match=r"^m\.json:\d+:\d+: "):
        parsers.parse_gbench("m.json", fixtures.megakernel_json()[:40])


def test_medians_of_repetitions():
    entries = [{"name": "BM_A/x/depth:1/manual_time", "run_name": "BM_A/x/depth:1/manual_time",
                "run_type": "iteration", "repetitions": 3, "real_time": t, "time_unit": "ms",
                "samples_per_second": s} for t, s in ((1.0, 10.0), (3.0, 30.0), (2.0, 50.0))]
    rows, skipped = analyse_gbench.gbench_rows({"entries": entries})
    assert len(rows) == 1 and skipped == 0
    assert (rows[0]["real_time"], rows[0]["samples_per_second"], rows[0]["_reps"]) == (2.0, 30.0, 3)
    assert rows[0]["_params"] == {"depth": "1"} and rows[0]["_seconds"] == pytest.approx(2e-3)
    rows, _ = analyse_gbench.gbench_rows({"entries": entries[:2]})
    assert "2 of 3 before the cut" in rows[0]["_how"]


def test_interpolation_in_log_log():
    # relMSE = 1/s exactly: the time to 1e-2 is 100 s.
    points = [(10.0, 0.1), (1000.0, 0.001)]
    assert analyse_time_error._interpolate_time(points, 1e-2) == pytest.approx(100.0)
    assert analyse_time_error._interpolate_time(points, 1e-4) is None


def test_formatting():
    assert formatting.fmt_si(2387490802.8) == "2.387 G"
    assert formatting.fmt_si(227427.7) == "227.4 k"
    assert formatting.fmt_si(10.0) == "10.00"
    assert formatting.fmt_ratio(1.676) == "1.68x"


def test_csv_and_jsonl_errors_name_file_and_line():
    with pytest.raises(formatting.InputError, match=r"^t\.csv:1: expected the header"):
        parsers.parse_time_error_csv("t.csv", "a,b\n")
    with pytest.raises(formatting.InputError, match=r"^t\.csv:3: expected 4 fields"):
        parsers.parse_time_error_csv("t.csv", "variant,spp,seconds,rel_mse\nv,8,0.1,0.2\nv,8\n")
    with pytest.raises(formatting.InputError, match=r"^s\.jsonl:2: neither render stats"):
        parsers.parse_jsonl("s.jsonl", '{"scene": "a", "samples_per_second": 5}\n{"x": 1}\n')
    with pytest.raises(formatting.InputError, match=r"^p\.txt:2: expected ROUND"):
        parsers.parse_pairs_txt("p.txt", "# c\n1 mega\n")


def test_run_grouping(tmp_path):
    run = fixtures.write_results(str(tmp_path))
    assert discovery.run_id_for(os.path.join(run, "throughput.jsonl"))[0] == fixtures.RUN
    assert discovery.run_id_for(str(tmp_path / "lavapipe_2027-01-02_pairs.txt"))[0] == "lavapipe_2027-01-02_pairs"
    runs = discovery.discover([str(tmp_path)])
    assert [r.id for r in runs] == [fixtures.RUN, "lavapipe_2027-01-02_pairs"]
    assert runs[0].date() == ("2027-01-01", "the benchmark context")
    assert runs[1].date() == ("2027-01-02", "the name")
    assert runs[0].commit == "1234abcd" and runs[0].note == "A synthetic run for the tests (commit 1234abcd)"
