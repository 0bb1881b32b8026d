"""The experiment file: scenes x variants x budgets (spp or seconds) x seeds, plus one
reference per scene. TOML (Python 3.11's tomllib) or JSON with the same structure; see
README.md in this folder for the schema. Parsing is strict: unknown keys, bad names and
wrong types are errors that name the key."""
import hashlib
import json
import os
import re
import tomllib

from ..references import manifest as stored_manifest

NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$")
MAX_FILE_NAME_BYTES = 255    # NAME_MAX on Linux, macOS and Windows file systems
MAX_NAME_CHARACTERS = 100    # a scene or variant name, with a job's suffixes, stays under it
# The renderer's --spp ceiling: time-budget jobs pass it with --time-limit.
MAX_SPP = 1 << 31
# The most seeds a count may ask for (each seed is a render per budget and variant).
MAX_SEED_COUNT = 10000

# Flags the runner sets itself: a variant or scene may not set them.
RESERVED_FLAGS = {"o", "output", "stats", "spp", "time-limit", "seed", "quiet", "frame"}


class ExperimentError(Exception):
    pass


def _err(where, msg):
    raise ExperimentError("%s: %s" % (where, msg))


def _check_keys(where, table, allowed, required=()):
    if not isinstance(table, dict):
        _err(where, "expected a table, got %s" % type(table).__name__)
    for k in table:
        if k not in allowed:
            _err(where, "unknown key '%s' (allowed: %s)" % (k, ", ".join(sorted(allowed))))
    for k in required:
        if k not in table:
            _err(where, "missing key '%s'" % k)


def _path(where, base_dir, value):
    """A path key, relative to the experiment file's folder; anything but a non-empty string is
    an error naming the key (the fuzzer found a list here ending in a TypeError traceback)."""
    if not isinstance(value, str) or not value or "\0" in value:
        _err(where, "expected a path (a non-empty string), got %r" % (value,))
    # A folder name longer than the file system takes failed only when the runner made it, as an
    # OSError (exit 1) after the file had been read as good (the fuzzer found it).
    for part in value.replace("\\", "/").split("/"):
        if len(os.fsencode(part)) > MAX_FILE_NAME_BYTES:
            _err(where, "a path component of %d bytes (at most %d): %r..." %
                 (len(os.fsencode(part)), MAX_FILE_NAME_BYTES, part[:40]))
    return os.path.normpath(os.path.join(base_dir, value))


def _check_name(where, name):
    if not isinstance(name, str) or not NAME_RE.match(name):
        _err(where, "name %r must be letters, digits, '_', '.', '+', '-' (no spaces or '/')" % (name,))
    if len(name) > MAX_NAME_CHARACTERS:
        _err(where, "a name of %d characters (at most %d: names become file names, with suffixes)" %
             (len(name), MAX_NAME_CHARACTERS))


def _flags(where, table):
    """A flag table: flag name (without '--') -> string | number | true (bare flag) | false
    (left out). Returns an ordered list of (flag, value-or-None)."""
    if table is None:
        return []
    if not isinstance(table, dict):
        _err(where, "flags must be a table of flag -> value")
    out = []
    for k, v in table.items():
        flag = k[2:] if k.startswith("--") else k
        if not re.match(r"^[A-Za-z0-9][A-Za-z0-9-]*$", flag):
            _err(where, "bad flag name %r" % k)
        if flag in RESERVED_FLAGS:
            _err(where, "flag '--%s' is set by the runner (use [budget] for spp, seconds and seeds)" % flag)
        if isinstance(v, bool):
            if v:
                out.append((flag, None))
        elif isinstance(v, (int, float, str)):
            out.append((flag, str(v)))
        else:
            _err(where, "flag '%s': value must be a string, number or boolean" % k)
    return out


def flags_to_argv(flags):
    argv = []
    for flag, value in flags:
        argv.append("--" + flag)
        if value is not None:
            argv.append(value)
    return argv


def merge_flags(*lists):
    """Later lists override earlier ones flag by flag; order of first appearance kept."""
    merged = {}
    for fl in lists:
        for flag, value in fl:
            merged[flag] = value
    return list(merged.items())


def _positive_list(where, value, kind):
    if not isinstance(value, list):
        value = [value]
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, kind) or v <= 0:
            _err(where, "each value must be a positive %s, got %r" % ("integer" if kind is int else "number", v))
        out.append(v)
    if len(set(out)) != len(out):
        _err(where, "values repeat")
    return sorted(out)


class Reference:
    """kind 'aperture' (a long render: spp and/or seconds, seed, extra flags, per_variant),
    'exr' (an existing file, e.g. a POV-Ray render; also a stored reference, `stored = NAME`:
    a line of a manifest of independent references, validation/references/manifest.txt, whose
    scene, resolution and depth are then in .stored) or 'command' (an argv template that
    writes {output})."""

    def __init__(self, where, table, base_dir):
        if isinstance(table, str):
            table = {"exr": table}
        _check_keys(where, table, {"spp", "seconds", "seed", "flags", "per_variant", "exr", "command", "label",
                                   "stored", "manifest"})
        kinds = [k for k in ("exr", "command", "stored") if k in table]
        if len(kinds) > 1:
            _err(where, "give one of 'exr', 'stored' or 'command', not %s" % " and ".join(kinds))
        self.label = table.get("label")
        self.per_variant = bool(table.get("per_variant", False))
        self.stored = None
        if "manifest" in table and kinds != ["stored"]:
            _err(where + ".manifest", "'manifest' goes with 'stored' only")
        if kinds == ["stored"]:
            # Read like the stored-reference CTest: the EXR beside the manifest, and the scene,
            # resolution and depth it was rendered at, which Scene and Experiment enforce.
            self.kind = "exr"
            if set(table) - {"stored", "manifest", "label"}:
                _err(where, "a 'stored' reference takes only 'manifest' and 'label'")
            name = table["stored"]
            if not isinstance(name, str) or not name:
                _err(where + ".stored", "expected the name of a stored reference, got %r" % (name,))
            path = _path(where + ".manifest", base_dir, table["manifest"]) if "manifest" in table \
                else stored_manifest.MANIFEST
            try:
                entries = stored_manifest.read(path)
            except stored_manifest.ManifestError as e:
                _err(where + ".manifest", str(e))
            if name not in entries:
                _err(where + ".stored", "'%s' is not in %s (stored references: %s)" % (
                    name, path, ", ".join(entries) or "none"))
            self.stored = entries[name]
            self.path = self.stored.exr
            if not os.path.exists(self.path):
                _err(where + ".stored", "%s (listed in %s:%d) does not exist" % (
                    self.path, path, self.stored.line))
            self.label = self.label or self.stored.label
        elif kinds == ["exr"]:
            self.kind = "exr"
            if set(table) - {"exr", "label"}:
                _err(where, "an 'exr' reference takes only 'label'")
            self.path = _path(where + ".exr", base_dir, table["exr"])
            self.label = self.label or os.path.basename(self.path)
        elif kinds == ["command"]:
            self.kind = "command"
            cmd = table["command"]
            if not (isinstance(cmd, list) and cmd and all(isinstance(c, str) for c in cmd)):
                _err(where, "'command' must be a non-empty list of strings")
            if not any("{output}" in c for c in cmd):
                _err(where, "'command' must contain {output} (the EXR it writes)")
            if set(table) - {"command", "label"}:
                _err(where, "a 'command' reference takes only 'label'")
            self.command = cmd
            self.label = self.label or os.path.basename(cmd[0])
        else:
            self.kind = "aperture"
            if "spp" not in table and "seconds" not in table:
                _err(where, "an Aperture reference needs 'spp' and/or 'seconds' (or give 'exr' or 'command')")
            self.spp = table.get("spp")
            self.seconds = table.get("seconds")
            if self.spp is not None:
                _positive_list(where + ".spp", self.spp, int)
            if self.seconds is not None:
                _positive_list(where + ".seconds", self.seconds, (int, float))
            self.seed = table.get("seed", 1000003)
            if isinstance(self.seed, bool) or not isinstance(self.seed, int) or not 0 <= self.seed < 2**32:
                _err(where + ".seed", "must be an integer in [0, 2^32)")
            self.flags = _flags(where + ".flags", table.get("flags"))
            if not self.label:
                parts = []
                if self.spp:
                    parts.append("%d spp" % self.spp)
                if self.seconds:
                    parts.append("%g s" % self.seconds)
                self.label = "Aperture " + ", ".join(parts)


class Scene:
    def __init__(self, where, table, base_dir):
        _check_keys(where, table, {"name", "file", "flags", "reference"})
        self.where = where
        self.reference = Reference(where + ".reference", table["reference"], base_dir) if "reference" in table else None
        stored = self.reference.stored if self.reference is not None else None
        if "file" in table:
            self.file = _path(where + ".file", base_dir, table["file"])
            if stored is not None and os.path.realpath(self.file) != os.path.realpath(stored.scene):
                _err(where + ".file", "%s is not the scene of stored reference '%s' (%s, %s:%d)" % (
                    self.file, stored.name, stored.scene, stored.manifest, stored.line))
        elif stored is not None:
            self.file = stored.scene   # a stored reference names its scene
        else:
            _err(where, "missing key 'file'")
        self.name = table.get("name") or os.path.splitext(os.path.basename(self.file))[0]
        _check_name(where + ".name", self.name)
        self.flags = _flags(where + ".flags", table.get("flags"))
        # A stored reference fixes the resolution (Experiment checks every variant's) and gives
        # the default depth, below [render]: a variant at another depth is what shows a bias.
        self.defaults = [] if stored is None else [("res", stored.resolution), ("max-depth", str(stored.max_depth))]


class Job:
    """One `aperture render`: scene x variant x budget x seed (or a reference render)."""

    def __init__(self, scene, variant, argv, spp=None, seconds=None, seed=0, is_reference=False):
        self.scene = scene          # Scene
        self.variant = variant      # variant name, or None for a shared reference
        self.render_args = argv     # flags after SCENE, without outputs
        self.spp = spp
        self.seconds = seconds
        self.seed = seed
        self.is_reference = is_reference
        key = json.dumps({"scene": scene.file, "args": argv}, sort_keys=True)
        self.hash = hashlib.sha1(key.encode()).hexdigest()[:10]
        budget = ("spp%d" % spp) if spp is not None and seconds is None else ("t%gs" % seconds)
        if is_reference:
            self.name = "%s__%s__%s" % (scene.name, variant or "shared", self.hash)
        else:
            self.name = "%s__%s__%s__seed%d__%s" % (scene.name, variant, budget, seed, self.hash)

    @property
    def budget_kind(self):
        return "seconds" if self.seconds is not None else "spp"

    def describe(self):
        if self.is_reference:
            return "reference %s/%s" % (self.scene.name, self.variant or "shared")
        b = ("%d spp" % self.spp) if self.budget_kind == "spp" else ("%g s" % self.seconds)
        return "%s/%s %s seed %d" % (self.scene.name, self.variant, b, self.seed)


class Experiment:
    def __init__(self, path, data):
        self.path = os.path.abspath(path)
        base = os.path.dirname(self.path)
        self.base_dir = base
        where = os.path.basename(path)
        _check_keys(where, data, {"name", "description", "output", "aperture", "jobs", "render", "scene",
                                  "variant", "budget", "baseline"},
                    required=("scene", "variant", "budget"))
        self.name = data.get("name") or os.path.splitext(os.path.basename(path))[0]
        _check_name(where + ": name", self.name)
        self.description = data.get("description", "")
        self.output = _path(where + ": output", base, data["output"]) if "output" in data else \
            os.path.join(base, self.name + ".results")
        self.aperture = _path(where + ": aperture", base, data["aperture"]) if data.get("aperture") else None
        self.jobs = data.get("jobs", 1)
        if isinstance(self.jobs, bool) or not isinstance(self.jobs, int) or self.jobs < 1:
            _err(where + ": jobs", "must be a positive integer")
        self.render_flags = _flags(where + ": [render]", data.get("render"))

        scenes = data["scene"]
        if isinstance(scenes, dict):
            scenes = [scenes]
        if not isinstance(scenes, list) or not scenes:
            _err(where + ": scene", "give at least one [[scene]]")
        self.scenes = [Scene("%s: scene[%d]" % (where, i), s, base) for i, s in enumerate(scenes)]
        names = [s.name for s in self.scenes]
        if len(set(names)) != len(names):
            _err(where + ": scene", "scene names repeat: %s" % names)

        variants = data["variant"]
        if not isinstance(variants, dict) or not variants:
            _err(where + ": variant", "give at least one [variant.NAME] table (it may be empty)")
        self.variants = {}
        for vname, vflags in variants.items():
            _check_name(where + ": variant", vname)
            self.variants[vname] = _flags("%s: variant.%s" % (where, vname), vflags)
        self.baseline = data.get("baseline", next(iter(self.variants)))
        if not isinstance(self.baseline, str):  # a list or table is unhashable: no traceback
            _err(where + ": baseline", "give the name of a variant as a string, not %r" % (self.baseline,))
        if self.baseline not in self.variants:
            _err(where + ": baseline", "'%s' is not a variant" % self.baseline)
        for scene in self.scenes:
            self._check_stored_resolution(where, scene)

        budget = data["budget"]
        _check_keys(where + ": [budget]", budget, {"spp", "seconds", "seeds"})
        self.spp = _positive_list(where + ": budget.spp", budget["spp"], int) if "spp" in budget else []
        self.seconds = _positive_list(where + ": budget.seconds", budget["seconds"], (int, float)) \
            if "seconds" in budget else []
        if not self.spp and not self.seconds:
            _err(where + ": [budget]", "give 'spp' and/or 'seconds'")
        seeds = budget.get("seeds", [0])
        if isinstance(seeds, int) and not isinstance(seeds, bool):
            # A count is expanded to 0..n-1, so it is bounded: 2^31 of them hung `experiment list`.
            seeds = list(range(seeds)) if 0 < seeds <= MAX_SEED_COUNT else None
        if not isinstance(seeds, list) or not seeds or any(
                isinstance(s, bool) or not isinstance(s, int) or not 0 <= s < 2**32 for s in seeds):
            _err(where + ": budget.seeds", "must be a list of integers in [0, 2^32) or a positive "
                 "count of at most %d" % MAX_SEED_COUNT)
        if len(set(seeds)) != len(seeds):
            _err(where + ": budget.seeds", "seeds repeat")
        self.seeds = seeds

    def _check_stored_resolution(self, where, scene):
        """A stored reference has one resolution: every render of its scene must have it."""
        ref = scene.reference
        if ref is None or ref.stored is None:
            return
        tables = [(where + ": [render]", self.render_flags), (scene.where + ".flags", scene.flags)] + \
            [("%s: variant.%s" % (where, v), f) for v, f in self.variants.items()]
        for table, flags in tables:
            res = dict(flags).get("res")
            if res is not None and res != ref.stored.resolution:
                _err(table, "res = %r, but stored reference '%s' is %s (%s:%d): the renders "
                     "must have the reference's resolution (leave 'res' out: the runner sets it)" % (
                         res, ref.stored.name, ref.stored.resolution, ref.stored.manifest, ref.stored.line))

    # -- job expansion -------------------------------------------------------------------------
    def base_flags(self, scene, variant):
        return merge_flags(scene.defaults, self.render_flags, scene.flags, self.variants[variant] if variant else [])

    def reference_job(self, scene, variant=None):
        """The Aperture render that serves as scene's reference (for variant when the
        reference is per_variant), or None when the reference is a file or command."""
        ref = scene.reference
        if ref is None or ref.kind != "aperture":
            return None
        flags = merge_flags(self.render_flags, scene.flags,
                            self.variants[variant] if (variant and ref.per_variant) else [], ref.flags)
        argv = flags_to_argv(flags)
        if ref.spp:
            argv += ["--spp", str(ref.spp)]
        else:
            argv += ["--spp", str(MAX_SPP)]
        if ref.seconds:
            argv += ["--time-limit", "%g" % ref.seconds]
        argv += ["--seed", str(ref.seed)]
        return Job(scene, variant if ref.per_variant else None, argv, spp=ref.spp, seconds=ref.seconds,
                   seed=ref.seed, is_reference=True)

    def reference_jobs(self):
        jobs = {}
        for scene in self.scenes:
            if scene.reference is None or scene.reference.kind != "aperture":
                continue
            for v in (self.variants if scene.reference.per_variant else [None]):
                j = self.reference_job(scene, v)
                jobs[j.name] = j
        return list(jobs.values())

    def jobs_list(self):
        """Every measured job, cheapest first within each seed, so that a partial run already
        has whole convergence curves for the first seeds."""
        jobs = []
        for seed in self.seeds:
            for scene in self.scenes:
                for budget_kind, values in (("spp", self.spp), ("seconds", self.seconds)):
                    for value in values:
                        for variant in self.variants:
                            argv = flags_to_argv(self.base_flags(scene, variant))
                            if budget_kind == "spp":
                                argv += ["--spp", str(value)]
                                spp, seconds = value, None
                            else:
                                argv += ["--spp", str(MAX_SPP), "--time-limit", "%g" % value]
                                spp, seconds = None, value
                            argv += ["--seed", str(seed)]
                            jobs.append(Job(scene, variant, argv, spp=spp, seconds=seconds, seed=seed))
        return jobs

    def reference_for(self, scene, variant):
        """('job', Job) | ('exr', path) | ('command', argv) | None for a scene and variant."""
        ref = scene.reference
        if ref is None:
            return None
        if ref.kind == "aperture":
            return ("job", self.reference_job(scene, variant))
        if ref.kind == "exr":
            return ("exr", ref.path)
        return ("command", ref.command)


def load(path):
    with open(path, "rb") as f:
        raw = f.read()
    try:
        if path.endswith(".json"):
            data = json.loads(raw.decode("utf-8"))
        else:
            data = tomllib.loads(raw.decode("utf-8"))
    except (tomllib.TOMLDecodeError, json.JSONDecodeError, UnicodeDecodeError) as e:
        raise ExperimentError("%s: %s" % (path, e)) from None
    return Experiment(path, data)
