"""A Mitsuba 3 install that starts. A copy of the install that lost its symbolic links (each
flattened into a small file holding its target's name, as `libpng-mitsuba.so.16` holding
"libpng-mitsuba.so.16.49.0" in ../shared/tools/mitsuba3 on 2026-12-22) cannot load its
libraries; `usable_launcher` then repairs a copy of it under the temporary directory, once."""

import hashlib
import os
import shutil
import subprocess
import tempfile

_LINK_FILE_MAX_BYTES = 255  # a file this small that names a sibling is a flattened link


def flattened_links(folder):
    """{name: target} of the files in folder that hold only the name of another file there."""
    links = {}
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name)
        if os.path.islink(path) or not os.path.isfile(path):
            continue
        if os.path.getsize(path) > _LINK_FILE_MAX_BYTES:
            continue
        with open(path, "rb") as f:
            data = f.read()
        try:
            target = data.decode("ascii").strip()
        except UnicodeDecodeError:
            continue
        if target and "/" not in target and target != name and \
                os.path.isfile(os.path.join(folder, target)):
            links[name] = target
    return links


def starts(launcher):
    try:
        r = subprocess.run([launcher, "-h"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return "Mitsuba version" in r.stdout


def usable_launcher(launcher):
    """launcher if it starts or its folder has no flattened links; otherwise the launcher of a
    repaired copy (the links restored), made once per install under the temporary directory."""
    if not os.path.exists(launcher) or starts(launcher):
        return launcher
    folder = os.path.dirname(os.path.realpath(launcher))
    links = flattened_links(folder)
    if not links:
        return launcher
    key = hashlib.sha256(folder.encode()).hexdigest()[:12]
    repaired = os.path.join(tempfile.gettempdir(), "aperture-mitsuba-" + key)
    copied = os.path.join(repaired, os.path.basename(launcher))
    if not starts(copied):
        staging = repaired + ".%d" % os.getpid()
        shutil.rmtree(staging, ignore_errors=True)
        shutil.copytree(folder, staging, symlinks=True)
        for name, target in links.items():
            os.remove(os.path.join(staging, name))
            os.symlink(target, os.path.join(staging, name))
        for root, dirs, files in os.walk(staging):  # the shared tree is read-only
            for n in dirs + files:
                p = os.path.join(root, n)
                if not os.path.islink(p):
                    os.chmod(p, os.stat(p).st_mode | 0o200)
        shutil.rmtree(repaired, ignore_errors=True)
        os.rename(staging, repaired)
    return copied
