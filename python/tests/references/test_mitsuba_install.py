"""usable_launcher: an install whose symbolic links were flattened into files naming their
targets is repaired into a copy that starts; a working one is used as it is."""
import os
import stat

from aperture_tools.references import mitsuba_install

# A stand-in launcher: it "starts" only when lib.so is a symbolic link (as the real one only
# loads when libpng-mitsuba.so.16 is).
LAUNCHER = """#!/bin/sh
HERE=$(dirname "$(readlink -f "$0")")
[ -L "$HERE/lib.so" ] && echo "Mitsuba version 3.x (test)" || echo "error: lib.so: invalid ELF header"
"""


def make_install(folder, flattened):
    os.makedirs(os.path.join(folder, "plugins"))
    with open(os.path.join(folder, "lib.so.1.0"), "w") as f:
        f.write("x" * 1000)  # a real library, too big to be a flattened link
    with open(os.path.join(folder, "plugins", "p.so"), "w") as f:
        f.write("plugin")
    if flattened:
        with open(os.path.join(folder, "lib.so"), "w") as f:
            f.write("lib.so.1.0")
    else:
        os.symlink("lib.so.1.0", os.path.join(folder, "lib.so"))
    launcher = os.path.join(folder, "mitsuba.sh")
    with open(launcher, "w") as f:
        f.write(LAUNCHER)
    os.chmod(launcher, 0o755)
    return launcher


def test_flattened_links_are_found(tmp_path):
    make_install(str(tmp_path / "m"), flattened=True)
    assert mitsuba_install.flattened_links(str(tmp_path / "m")) == {"lib.so": "lib.so.1.0"}


def test_a_flattened_install_is_repaired_into_a_copy_that_starts(tmp_path, monkeypatch):
    monkeypatch.setattr(mitsuba_install.tempfile, "gettempdir", lambda: str(tmp_path / "tmp"))
    os.makedirs(str(tmp_path / "tmp"))
    launcher = make_install(str(tmp_path / "m"), flattened=True)
    for root, dirs, files in os.walk(str(tmp_path / "m")):  # read-only, as ../shared is
        for n in files:
            os.chmod(os.path.join(root, n), stat.S_IRUSR | stat.S_IXUSR)
    assert not mitsuba_install.starts(launcher)
    repaired = mitsuba_install.usable_launcher(launcher)
    assert repaired != launcher and mitsuba_install.starts(repaired)
    folder = os.path.dirname(repaired)
    assert os.readlink(os.path.join(folder, "lib.so")) == "lib.so.1.0"
    assert os.path.isfile(os.path.join(folder, "plugins", "p.so"))
    assert mitsuba_install.usable_launcher(launcher) == repaired  # made once, then reused


def test_a_working_install_is_used_as_it_is(tmp_path):
    launcher = make_install(str(tmp_path / "m"), flattened=False)
    assert mitsuba_install.usable_launcher(launcher) == launcher
