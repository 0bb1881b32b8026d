"""Tests of aperture_tools.references."""
