"""validation/references/manifest.txt: the stored references of independent renderers, one line
each (`name | scene | resolution | max depth | Aperture spp in the CTest | reference spp per run
x runs | tool and version | command | date | covers`), written by `regenerate`. Read by the
experiment runner (`reference = { stored = "NAME" }`) and by bench/sampler_error.sh; the C++
CTest (validation/references/stored_references_test.cpp) reads the same columns."""
import os
import re

from aperture_tools import REPOSITORY_ROOT as ROOT

REFERENCES_DIR = os.path.join(ROOT, "validation", "references")
MANIFEST = os.path.join(REFERENCES_DIR, "manifest.txt")
COLUMNS = ["name", "scene", "resolution", "max_depth", "check_spp", "reference_spp", "tool", "command", "date",
           "covers"]


class ManifestError(Exception):
    pass


class StoredReference:
    """One manifest line. scene and exr are absolute paths; width, height and max_depth ints."""

    def __init__(self, fields, manifest, line):
        self.manifest, self.line = manifest, line
        for k, v in zip(COLUMNS, fields):
            setattr(self, k, v)
        where = "%s:%d" % (manifest, line)
        m = re.match(r"^(\d+)x(\d+)$", self.resolution)
        if not m:
            raise ManifestError("%s: resolution %r is not WxH" % (where, self.resolution))
        self.width, self.height = int(m.group(1)), int(m.group(2))
        if not self.max_depth.isdigit():
            raise ManifestError("%s: max depth %r is not an integer" % (where, self.max_depth))
        self.max_depth = int(self.max_depth)
        base = os.path.dirname(os.path.abspath(manifest))
        # Scenes are listed from the repository root (the manifest sits two folders below it).
        self.scene = os.path.normpath(os.path.join(base, "..", "..", self.scene))
        self.exr = os.path.join(base, self.name + ".exr")

    @property
    def label(self):
        return "%s (stored %s)" % (self.tool.split(" (")[0], self.name)


def read(path=MANIFEST):
    """{name: StoredReference} in file order; a malformed line is an error naming FILE:LINE."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise ManifestError("%s: cannot read the manifest of stored references (%s)" % (path, e.strerror)) from None
    except UnicodeDecodeError as e:
        raise ManifestError("%s: not a text manifest of stored references (%s)" % (path, e.reason)) from None
    refs = {}
    for i, raw in enumerate(text.splitlines(), 1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        fields = [f.strip() for f in raw.split("|")]
        if len(fields) != len(COLUMNS):
            raise ManifestError("%s:%d: expected %d '|'-separated fields (%s), got %d" % (
                path, i, len(COLUMNS), ", ".join(COLUMNS), len(fields)))
        ref = StoredReference(fields, path, i)
        if ref.name in refs:
            raise ManifestError("%s:%d: reference '%s' repeats (first on line %d)" % (
                path, i, ref.name, refs[ref.name].line))
        refs[ref.name] = ref
    return refs
