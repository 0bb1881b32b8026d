"""Aperture's Python side: the experiment runner and its convergence reports
(aperture_tools.experiments, what `aperture experiment` runs), the POV-Ray reference driver
(aperture_tools.povray_reference), the benchmark report (aperture_tools.bench_report), and what
they share: images (OpenImageIO), image_metrics (error metrics and the per-pixel Welch test,
scipy) and browser (headless Chromium over the DevTools protocol).

Importable with python/ on PYTHONPATH (CTest and the `aperture experiment` launcher set it):
    PYTHONPATH=python /usr/bin/python3 -m aperture_tools.experiments --help
"""
import os

PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
# python/, the folder that goes on PYTHONPATH (Slurm scripts and tests pass it on).
PYTHON_ROOT = os.path.dirname(PACKAGE_DIR)
REPOSITORY_ROOT = os.path.dirname(PYTHON_ROOT)
