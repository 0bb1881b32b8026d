#!/usr/bin/env python3
"""Tests of bench/report/make_report.py (CTest: bench_report). Standard library only.

End to end on the stored bench/results (exit status, the tables and charts, a value the test
derives from the input itself, determinism, --doc), and the parser pieces on small inputs: cut-off
Google Benchmark JSON, malformed JSON/JSONL/CSV naming the file and line."""

import io
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import unittest
from contextlib import redirect_stderr

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools.bench_report import analyse_gbench, analyse_time_error, discovery, formatting, parsers

RESULTS = os.path.join(ROOT, "bench", "results")
H100 = os.path.join(RESULTS, "h100_2026-12-14")


class make_report:  # noqa: N801 - the names the tests below were written against
    parse_gbench = staticmethod(parsers.parse_gbench)
    parse_jsonl = staticmethod(parsers.parse_jsonl)
    parse_pairs_txt = staticmethod(parsers.parse_pairs_txt)
    parse_time_error_csv = staticmethod(parsers.parse_time_error_csv)
    gbench_rows = staticmethod(analyse_gbench.gbench_rows)
    _interpolate_time = staticmethod(analyse_time_error._interpolate_time)
    run_id_for = staticmethod(discovery.run_id_for)
    InputError = formatting.InputError
    fmt_si = staticmethod(formatting.fmt_si)
    fmt_ratio = staticmethod(formatting.fmt_ratio)


def run_script(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "aperture_tools.bench_report", *args], cwd=cwd or ROOT,
                          capture_output=True, text=True)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


class EndToEnd(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="bench_report_")
        cls.out = os.path.join(cls.tmp, "a")
        cls.result = run_script(RESULTS, "-o", cls.out)
        cls.report = read(os.path.join(cls.out, "report.md")) if cls.result.returncode == 0 else ""

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_exit_status(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_tables_and_charts_exist(self):
        for name in ["report.md", "h100_2026-12-14-throughput.svg", "h100_2026-12-14-time_error.svg",
                     "h100_2026-12-14-megakernel-depth.svg", "h100_2026-12-14-wavefront-wavefront.svg",
                     "lavapipe_2026-12-14_wavefront_128x128_4spp-wavefront.svg"]:
            self.assertTrue(os.path.isfile(os.path.join(self.out, name)), name)
        for heading in ["### Throughput per kernel [h100_2026-12-14/throughput]",
                        "### Time to error per variant [h100_2026-12-14/time_error]",
                        "### Megakernel: depth sweep, closed vs open [h100_2026-12-14/megakernel/depth]",
                        "[h100_2026-12-14/wavefront/wavefront]", "[mesh_2026-12-13/mesh]"]:
            self.assertIn(heading, self.report)

    def test_svgs_are_well_formed_and_titled(self):
        import xml.etree.ElementTree as ET
        for name in sorted(os.listdir(self.out)):
            if name.endswith(".svg"):
                root = ET.parse(os.path.join(self.out, name)).getroot()
                texts = [t.text or "" for t in root.iter("{http://www.w3.org/2000/svg}text")]
                self.assertRegex(texts[0], r"\d{4}-\d{2}-\d{2}", name)  # the title has the date

    def test_baked_throughput_median_from_the_input(self):
        rates = {}
        with open(os.path.join(H100, "throughput.jsonl"), encoding="utf-8") as f:
            for line in f:
                record = json.loads(line)
                rates.setdefault(record["kernel_features"], []).append(record["samples_per_second"])
        baked = statistics.median(rates["baked none"])
        generic = statistics.median(rates["generic"])
        row = next(l for l in self.report.splitlines() if "| baked none |" in l)
        self.assertIn(f"**{baked / 1e9:.3f} G**", row)
        self.assertIn(f"{baked / generic:.2f}x", row)

    def test_cut_off_files_report_their_recovered_entries(self):
        for name in ["megakernel.json", "wavefront.json"]:
            text = read(os.path.join(H100, name))
            whole = len(re.findall(r"^    \},?$", text, re.M))  # entries closed at their indent
            self.assertFalse(text.rstrip().endswith("]\n}"), "the stored file is no longer cut off?")
            self.assertIn(f"is cut off (no closing `]}}`): {whole} whole entries recovered", self.report)
            self.assertIn(f"recovered {whole} whole entries", self.result.stderr)

    def test_time_to_error_ratio_uses_the_same_file(self):
        row = next(l for l in self.report.splitlines() if l.startswith("| megakernel-generic | "))
        self.assertIn("| 1.00x |", row)

    def test_deterministic(self):
        again = os.path.join(self.tmp, "b")
        result = run_script(RESULTS, "-o", again)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(sorted(os.listdir(self.out)), sorted(os.listdir(again)))
        for name in os.listdir(self.out):
            with open(os.path.join(self.out, name), "rb") as a, open(os.path.join(again, name), "rb") as b:
                self.assertEqual(a.read(), b.read(), name)

    def test_doc_blocks_are_refilled(self):
        doc = os.path.join(self.tmp, "doc.md")
        with open(doc, "w", encoding="utf-8") as f:
            f.write("# prose\n<!-- BEGIN report:h100_2026-12-14/throughput -->\nstale\n<!-- END report -->\nkept\n")
        result = run_script(RESULTS, "-o", os.path.join(self.tmp, "charts"), "--doc", doc)
        self.assertEqual(result.returncode, 0, result.stderr)
        text = read(doc)
        self.assertNotIn("stale", text)
        self.assertIn("| baked none |", text)
        self.assertIn("](charts/h100_2026-12-14-throughput.svg)", text)
        self.assertTrue(text.startswith("# prose\n") and text.endswith("<!-- END report -->\nkept\n"))
        with open(doc, "w", encoding="utf-8") as f:
            f.write("x\n<!-- BEGIN report:nosuch/run -->\n<!-- END report -->\n")
        result = run_script(RESULTS, "-o", os.path.join(self.tmp, "charts"), "--doc", doc)
        self.assertEqual(result.returncode, 1)
        self.assertIn("doc.md:2: no fragment nosuch/run", result.stderr)


class BadInput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="bench_report_bad_")
        self.run_dir = os.path.join(self.tmp, "gpu_2027-01-01")
        shutil.copytree(H100, self.run_dir)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def expect_error(self, name, pattern):
        result = run_script(self.tmp, "-o", os.path.join(self.tmp, "out"))
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn(name, result.stderr)
        self.assertRegex(result.stderr, pattern)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "out", "report.md")))

    def test_malformed_jsonl_line(self):
        path = os.path.join(self.run_dir, "throughput.jsonl")
        lines = read(path).splitlines(True)
        lines[1] = lines[1][:40] + "\n"
        with open(path, "w", encoding="utf-8") as f:
            f.writelines(lines)
        self.expect_error("throughput.jsonl", r"throughput\.jsonl:2: not valid JSON")

    def test_malformed_csv_line(self):
        path = os.path.join(self.run_dir, "time_error.csv")
        with open(path, "a", encoding="utf-8") as f:
            f.write("wavefront-scan,4096,fast,0.1\n")
        lines = read(path).count("\n")
        self.expect_error("time_error.csv", rf"time_error\.csv:{lines}: spp must be an integer")

    def test_corrupt_benchmark_json(self):
        path = os.path.join(self.run_dir, "wavefront.json")
        text = read(path)
        cut = text.index('"family_index": 1')
        with open(path, "w", encoding="utf-8") as f:
            f.write(text[:cut] + "@@" + text[cut:])
        self.expect_error("wavefront.json", r"wavefront\.json:\d+:\d+: not valid Google Benchmark JSON")

    def test_two_files_of_one_kind_in_a_run_keep_their_own_ids(self):
        shutil.copy(os.path.join(self.run_dir, "throughput.jsonl"), os.path.join(self.run_dir, "again.jsonl"))
        result = run_script(self.tmp, "-o", os.path.join(self.tmp, "out"))
        self.assertEqual(result.returncode, 0, result.stderr)
        report = read(os.path.join(self.tmp, "out", "report.md"))
        self.assertIn("[gpu_2027-01-01/throughput]", report)
        self.assertIn("[gpu_2027-01-01/again/throughput]", report)
        self.assertTrue(os.path.isfile(os.path.join(self.tmp, "out", "gpu_2027-01-01-again-throughput.svg")))

    def test_json_that_is_not_google_benchmark(self):
        with open(os.path.join(self.run_dir, "stats.json"), "w", encoding="utf-8") as f:
            f.write('{"samples_per_second": 1}\n')
        self.expect_error("stats.json", r"no top-level \"benchmarks\" array")


class Parsers(unittest.TestCase):
    def test_gbench_cut_inside_an_entry(self):
        text = read(os.path.join(H100, "megakernel.json"))
        starts = [m.start() for m in re.finditer(r"^    \{$", text, re.M)]
        for cut_at in (starts[3] + 30, starts[3] + 2, starts[3] + text[starts[3]:].index('"name": "') + 12):
            parsed = make_report.parse_gbench("m.json", text[:cut_at])
            self.assertTrue(parsed["truncated"])
            self.assertEqual(parsed["recovered"], 3)
        parsed = make_report.parse_gbench("m.json", text[:starts[0]])
        self.assertEqual(parsed["recovered"], 0)
        self.assertEqual(parsed["context"]["device"], "NVIDIA H100 80GB HBM3")

    def test_gbench_whole_file(self):
        text = json.dumps({"context": {"date": "2027-01-01T00:00:00"}, "benchmarks": [{"name": "BM_X"}]})
        parsed = make_report.parse_gbench("x.json", text)
        self.assertEqual((parsed["truncated"], parsed["recovered"]), (False, 1))

    def test_gbench_cut_in_the_context_is_an_error(self):
        text = read(os.path.join(H100, "megakernel.json"))
        with self.assertRaisesRegex(make_report.InputError, r"^m\.json:\d+:\d+: "):
            make_report.parse_gbench("m.json", text[:200])

    def test_medians_of_repetitions(self):
        entries = [{"name": "BM_A/x/depth:1/manual_time", "run_name": "BM_A/x/depth:1/manual_time",
                    "run_type": "iteration", "repetitions": 3, "real_time": t, "time_unit": "ms",
                    "samples_per_second": s} for t, s in ((1.0, 10.0), (3.0, 30.0), (2.0, 50.0))]
        rows, skipped = make_report.gbench_rows({"entries": entries})
        self.assertEqual(len(rows), 1)
        self.assertEqual((rows[0]["real_time"], rows[0]["samples_per_second"], rows[0]["_reps"]), (2.0, 30.0, 3))
        self.assertEqual(rows[0]["_params"], {"depth": "1"})
        rows, _ = make_report.gbench_rows({"entries": entries[:2]})
        self.assertIn("2 of 3 before the cut", rows[0]["_how"])

    def test_interpolation_in_log_log(self):
        # relMSE = 1/s exactly: the time to 1e-2 is 100 s.
        points = [(10.0, 0.1), (1000.0, 0.001)]
        self.assertAlmostEqual(make_report._interpolate_time(points, 1e-2), 100.0)
        self.assertIsNone(make_report._interpolate_time(points, 1e-4))

    def test_formatting(self):
        self.assertEqual(make_report.fmt_si(2387490802.8), "2.387 G")
        self.assertEqual(make_report.fmt_si(227427.7), "227.4 k")
        self.assertEqual(make_report.fmt_si(10.0), "10.00")
        self.assertEqual(make_report.fmt_ratio(1.676), "1.68x")

    def test_csv_and_jsonl_errors_name_file_and_line(self):
        with self.assertRaisesRegex(make_report.InputError, r"^t\.csv:1: expected the header"):
            make_report.parse_time_error_csv("t.csv", "a,b\n")
        with self.assertRaisesRegex(make_report.InputError, r"^t\.csv:3: expected 4 fields"):
            make_report.parse_time_error_csv("t.csv", "variant,spp,seconds,rel_mse\nv,8,0.1,0.2\nv,8\n")
        with self.assertRaisesRegex(make_report.InputError, r"^s\.jsonl:2: neither render stats"):
            make_report.parse_jsonl("s.jsonl", '{"scene": "a", "samples_per_second": 5}\n{"x": 1}\n')
        with self.assertRaisesRegex(make_report.InputError, r"^p\.txt:2: expected ROUND"):
            make_report.parse_pairs_txt("p.txt", "# c\n1 mega\n")

    def test_run_grouping(self):
        self.assertEqual(make_report.run_id_for(os.path.join(H100, "throughput.jsonl"))[0], "h100_2026-12-14")
        self.assertEqual(make_report.run_id_for(os.path.join(RESULTS, "mesh_2026-12-13.jsonl"))[0],
                         "mesh_2026-12-13")


if __name__ == "__main__":
    unittest.main(verbosity=2)
