"""The benchmark report: bench/results -> Markdown tables and matplotlib SVG charts, refilled
into docs/performance.md. `python3 -m aperture_tools.bench_report` (cli.py)."""
