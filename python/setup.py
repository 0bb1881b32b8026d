"""The pip route (`pip install --no-build-isolation -e python/`): the extension module
aperture._aperture is built by the project's own CMake, then copied into the package. Nothing
is downloaded: setuptools, wheel, pybind11-dev and the C++ toolchain come from Debian
(quickstart.sh).

Which build folder: APERTURE_BUILD_DIR, else the repository's build/ when it was configured for
an interpreter of this one's ABI (the same extension suffix), else build-python-TAG/ configured
for this interpreter. Only the module's target is built there.
"""
import os
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
REPOSITORY = os.path.dirname(HERE)
SUFFIX = sysconfig.get_config_var("EXT_SUFFIX")


def _cached_python(build_dir):
    """Python_EXECUTABLE of a configured build folder, or None."""
    cache = os.path.join(build_dir, "CMakeCache.txt")
    if not os.path.exists(cache):
        return None
    with open(cache) as f:
        for line in f:
            if line.startswith("Python_EXECUTABLE:"):
                return line.split("=", 1)[1].strip()
    return ""


def _suffix_of(python):
    try:
        return subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_config_var("
                               "'EXT_SUFFIX'))"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def build_folder():
    """(folder, whether it must be configured for this interpreter)."""
    given = os.environ.get("APERTURE_BUILD_DIR")
    if given:
        cached = _cached_python(given)
        return given, cached is None or _suffix_of(cached) != SUFFIX
    default = os.path.join(REPOSITORY, "build")
    cached = _cached_python(default)
    if cached and _suffix_of(cached) == SUFFIX:
        return default, False
    return os.path.join(REPOSITORY, "build-python-" + sys.implementation.cache_tag), True


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        folder, configure = build_folder()
        if configure:
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.run(["cmake", "-S", REPOSITORY, "-B", folder, *generator,
                            "-DCMAKE_BUILD_TYPE=Release", "-DPython_EXECUTABLE=" + sys.executable],
                           check=True)
        jobs = os.environ.get("APERTURE_JOBS", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", folder, "--target", "aperture_python", "--parallel",
                        jobs], check=True)
        built = os.path.join(folder, "python_module", "_aperture" + SUFFIX)
        if not os.path.exists(built):
            raise RuntimeError("%s was not built (is pybind11-dev installed? see the CMake "
                               "output: 'Python module: not built')" % built)
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        # Under another name first: a running process may have the old module mapped.
        partial = target + ".partial"
        shutil.copyfile(built, partial)
        os.replace(partial, target)


setup(ext_modules=[Extension("aperture._aperture", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
