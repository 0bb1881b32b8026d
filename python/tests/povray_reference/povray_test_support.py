"""Shared setup of the POV-Ray CTest scripts: binaries from the command line, scratch folders."""
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)


def binaries():
    """(aperture, aperture-exr2pfm) from argv[1:3] (CTest passes them), else the build tree."""
    import povray_reference
    if len(sys.argv) >= 3:
        return sys.argv[1], sys.argv[2]
    return povray_reference.default_binary("aperture"), povray_reference.default_binary("aperture-exr2pfm")


class Scratch:
    def __enter__(self):
        self.path = tempfile.mkdtemp(prefix="aperture-povray-")
        return self.path

    def __exit__(self, *exc):
        if os.environ.get("APERTURE_KEEP_SCRATCH"):
            print("kept", self.path)
        else:
            shutil.rmtree(self.path, ignore_errors=True)


failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def finish():
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("all checks passed")
