"""A bounded mutation fuzzer for experiment files, driven through `aperture experiment list`
(the CLI, so it does not depend on where the reader's Python module lives). Seeds are a TOML
and a JSON experiment written here, the shipped examples (validation/experiments/examples/) and
the inputs that once failed (fuzz/regressions/experiment_file/), each first checked as it is;
each round mutates one (lines dropped, duplicated or swapped, values replaced by edge cases,
bytes inserted, flipped or cut) and checks the contract: exit status 0, or 2 with an `error:`
line, never a Python traceback, never over 20 s. Failing inputs are saved to
$APERTURE_FUZZ_ARTIFACTS (default: aperture_expfile_fuzz in the temporary folder).

30 s by default: APERTURE_FUZZ_SECONDS=S runs longer, APERTURE_FUZZ_SEED=N replays a run's
mutations (its seed is printed)."""
import glob
import os
import random
import shutil
import subprocess
import tempfile
import time

from aperture_tools import REPOSITORY_ROOT

TOML_SEED = """name = "fuzz"
description = "a seed"
output = "out"
jobs = 1
baseline = "path"
[render]
res = "16x16"
max-depth = 8
[[scene]]
name = "sample"
file = "scene.txt"
flags = { max-depth = 6 }
reference = { spp = 64, seed = 99 }
[variant.path]
integrator = "path"
[variant.direct]
integrator = "direct"
[budget]
spp = [1, 4, 16]
seconds = [0.5, 2]
seeds = [0, 1]
"""

JSON_SEED = """{"name": "fuzz", "output": "out", "render": {"res": "16x16"},
 "scene": [{"name": "s", "file": "scene.txt", "reference": {"spp": 64}}],
 "variant": {"path": {"integrator": "path"}, "direct": {"integrator": "direct", "spp": 2}},
 "budget": {"spp": [1, 2], "seeds": 2}}
"""

EDGE_VALUES = ["0", "-1", "1e309", "-1e309", "nan", "inf", "1.5", "99999999999999999999", '""',
               '"x"', "[]", "{}", "[[]]", "true", "false", "null", '"../../.."', '"/"', "[1, -1]",
               '"' + "a" * 5000 + '"', "[" + ", ".join(["1"] * 2000) + "]", '"\\u0000"', "{ a = 1 }",
               "[0.0000001]", "2147483648", "-0"]


def mutate(rng, text):
    lines = text.split("\n")
    for _ in range(rng.randint(1, 4)):
        op = rng.randrange(8)
        i = rng.randrange(len(lines)) if lines else 0
        if op == 0 and lines:
            del lines[i]
        elif op == 1 and lines:
            lines.insert(i, lines[rng.randrange(len(lines))])
        elif op == 2 and len(lines) > 1:
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
        elif op == 3 and lines and ("=" in lines[i] or ":" in lines[i]):
            sep = "=" if "=" in lines[i] else ":"
            key = lines[i].split(sep, 1)[0]
            lines[i] = key + sep + " " + rng.choice(EDGE_VALUES)
        elif op == 4 and lines:
            at = rng.randint(0, len(lines[i]))
            lines[i] = lines[i][:at] + rng.choice(["[", "]", "{", "}", '"', ",", "=", "#", "\\",
                                                   "\x00", "\xff", "[[", "]]", "\t"]) + lines[i][at:]
        elif op == 5 and lines:
            lines[i] = lines[i][: rng.randint(0, len(lines[i]))]
        elif op == 6:
            lines.insert(i, rng.choice(["[render]", "[[scene]]", "[budget]", "[variant.x]",
                                        "unknown = 1", "[variant.path]", 'file = "scene.txt"']))
        else:
            data = bytearray("\n".join(lines).encode("utf-8", "surrogateescape"))
            if data:
                data[rng.randrange(len(data))] = rng.randrange(256)
            return bytes(data)
    return "\n".join(lines).encode("utf-8", "surrogateescape")


def seed_files():
    """The shipped examples and the saved failures; the examples must be there (a moved
    folder would otherwise shrink the fuzzer's seeds without a word)."""
    examples = sorted(glob.glob(os.path.join(REPOSITORY_ROOT, "validation", "experiments", "examples", "*")))
    regressions = sorted(glob.glob(os.path.join(REPOSITORY_ROOT, "fuzz", "regressions", "experiment_file", "*")))
    assert examples, "no experiment examples in validation/experiments/examples/"
    return [p for p in examples + regressions if os.path.isfile(p)]


def test_mutated_experiment_files_are_accepted_or_rejected_cleanly(aperture_binary):
    aperture = os.path.abspath(aperture_binary)
    seconds = float(os.environ.get("APERTURE_FUZZ_SECONDS", 30.0))
    seed = int(os.environ.get("APERTURE_FUZZ_SEED", int(time.time())))
    artifacts = os.environ.get("APERTURE_FUZZ_ARTIFACTS",
                               os.path.join(tempfile.gettempdir(), "aperture_expfile_fuzz"))
    rng = random.Random(seed)
    print(f"expfile fuzz: random seed {seed} (rerun with APERTURE_FUZZ_SEED={seed})")
    seeds = [(".toml", TOML_SEED), (".json", JSON_SEED)]
    for path in seed_files():
        with open(path, encoding="utf-8", errors="surrogateescape") as f:
            seeds.append((os.path.splitext(path)[1], f.read()))
    work = tempfile.mkdtemp(prefix="aperture_expfile_fuzz_")
    failures = runs = 0
    problems = []
    counts = {0: 0, 2: 0}
    try:
        with open(os.path.join(work, "scene.txt"), "w") as f:
            f.write("")  # exists, so the reader gets past the scene check to the rest
        end = time.time() + seconds
        replay = [(ext, text.encode("utf-8", "surrogateescape")) for ext, text in seeds[2:]]
        while replay or time.time() < end:
            if replay:
                ext, data = replay.pop(0)
            else:
                ext, text = rng.choice(seeds)
                data = mutate(rng, text)
            path = os.path.join(work, "exp" + ext)
            with open(path, "wb") as f:
                f.write(data)
            runs += 1
            problem = ""
            try:
                p = subprocess.run([aperture, "experiment", "list", path], cwd=work,
                                   capture_output=True, timeout=20)
                err = p.stderr.decode("utf-8", "replace")
                if "Traceback" in err:
                    problem = "Python traceback"
                elif p.returncode == 2 and "error:" not in err:
                    problem = "exit 2 without an error: line"
                elif p.returncode not in (0, 2):
                    problem = f"exit status {p.returncode}"
                else:
                    counts[p.returncode] += 1
            except subprocess.TimeoutExpired:
                problem, err = "hang (over 20 s)", ""
            if problem:
                failures += 1
                os.makedirs(artifacts, exist_ok=True)
                saved = os.path.join(artifacts, f"failure-{seed}-{runs}{ext}")
                with open(saved, "wb") as f:
                    f.write(data)
                problems.append(f"{problem} on {saved}\n{err[-2000:]}")
        print(f"expfile fuzz: {runs} inputs in {seconds:.0f} s: {counts[0]} accepted, "
              f"{counts[2]} rejected with an error, {failures} failures")
        assert runs > len(seeds) - 2, "no mutated input ran"
        assert not problems, ("%d failing input(s), seed %d:\n" % (failures, seed)) + "\n".join(problems[:5])
    finally:
        shutil.rmtree(work, ignore_errors=True)
