"""Experiments: scenes x variants x budgets x seeds rendered by `aperture render`, measured
against references, written as a results table and a static HTML convergence report.
`python3 -m aperture_tools.experiments` is `aperture experiment` (cli.py)."""
