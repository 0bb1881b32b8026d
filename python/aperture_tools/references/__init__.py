"""Stored references from an independent renderer (Mitsuba 3): mitsuba_reference renders one
scene as R independent runs, stack_runs turns the runs into one EXR with the variance of their
mean, regenerate rewrites validation/references/ (its EXRs and manifest.txt, which the CTest
stored_references_tests reads). Run as python3 -m aperture_tools.references.MODULE."""
