"""The experiment file: schema, job expansion, job identity, strict errors."""
import json
import os

import pytest

from .experiment_helpers import EXAMPLES, write_experiment
from aperture_tools.experiments import experiment_file


def test_shipped_examples_parse():
    examples = EXAMPLES
    names = sorted(n for n in os.listdir(examples) if n.endswith((".toml", ".json")))
    assert names, "no examples shipped"
    for n in names:
        e = experiment_file.load(os.path.join(examples, n))
        assert e.jobs_list()
        for s in e.scenes:
            if s.reference is not None and s.reference.kind == "exr":
                continue
            assert os.path.exists(s.file), s.file


def test_expansion_counts_and_flags(tmp_path):
    path = write_experiment(str(tmp_path), """
        name = "x"
        [render]
        res = "16x16"
        max-depth = 8
        [[scene]]
        file = "scene.txt"
        flags = { max-depth = 4 }
        reference = { spp = 100, seed = 7 }
        [[scene]]
        name = "other"
        file = "scene.txt"
        [variant.a]
        integrator = "path"
        [variant.b]
        integrator = "direct"
        validate = true
        strict = false
        [budget]
        spp = [8, 2]
        seconds = [0.5]
        seeds = 3
    """)
    e = experiment_file.load(path)
    jobs = e.jobs_list()
    assert len(jobs) == 2 * 2 * 3 * 3  # scenes x variants x budgets x seeds
    assert [s.name for s in e.scenes] == ["scene", "other"]
    assert e.spp == [2, 8] and e.seconds == [0.5] and e.seeds == [0, 1, 2]
    b = next(j for j in jobs if j.scene.name == "scene" and j.variant == "b" and j.spp == 8 and j.seed == 2)
    # [render] < scene flags < variant flags; true is a bare flag, false is left out.
    assert b.render_args == ["--res", "16x16", "--max-depth", "4", "--integrator", "direct", "--validate",
                             "--spp", "8", "--seed", "2"]
    t = next(j for j in jobs if j.seconds == 0.5 and j.variant == "a" and j.scene.name == "other")
    assert t.render_args[-6:] == ["--spp", str(experiment_file.MAX_SPP), "--time-limit", "0.5", "--seed", "0"]
    # Cheapest first within a seed; all of seed 0 before seed 1.
    assert [j.seed for j in jobs] == sorted(j.seed for j in jobs)
    refs = e.reference_jobs()
    assert len(refs) == 1 and refs[0].render_args == ["--res", "16x16", "--max-depth", "4", "--spp", "100",
                                                      "--seed", "7"]
    assert e.reference_for(e.scenes[1], "a") is None
    names = [j.name for j in jobs]
    assert len(set(names)) == len(names)


def test_job_identity_follows_render_arguments(tmp_path):
    body = """
        [[scene]]
        file = "scene.txt"
        [variant.v]
        max-depth = %d
        [budget]
        spp = [4]
    """
    a = experiment_file.load(write_experiment(str(tmp_path), body % 3)).jobs_list()[0]
    a2 = experiment_file.load(write_experiment(str(tmp_path), body % 3)).jobs_list()[0]
    b = experiment_file.load(write_experiment(str(tmp_path), body % 5)).jobs_list()[0]
    assert a.name == a2.name and a.hash == a2.hash
    assert a.hash != b.hash and a.name != b.name


def test_json_is_the_same_schema(tmp_path):
    toml_path = write_experiment(str(tmp_path), """
        name = "same"
        [[scene]]
        file = "scene.txt"
        reference = { exr = "ref.exr" }
        [variant.p]
        integrator = "path"
        [budget]
        spp = [1, 2]
        seeds = [4]
    """)
    data = {"name": "same", "scene": [{"file": "scene.txt", "reference": {"exr": "ref.exr"}}],
            "variant": {"p": {"integrator": "path"}}, "budget": {"spp": [1, 2], "seeds": [4]}}
    json_path = os.path.join(str(tmp_path), "exp.json")
    with open(json_path, "w") as f:
        json.dump(data, f)
    a, b = experiment_file.load(toml_path), experiment_file.load(json_path)
    assert [j.name for j in a.jobs_list()] == [j.name for j in b.jobs_list()]
    assert a.scenes[0].reference.kind == "exr"
    assert a.scenes[0].reference.path == os.path.join(str(tmp_path), "ref.exr")


def test_per_variant_and_command_references(tmp_path):
    e = experiment_file.load(write_experiment(str(tmp_path), """
        [[scene]]
        name = "s1"
        file = "scene.txt"
        reference = { spp = 64, per_variant = true }
        [[scene]]
        name = "s2"
        file = "scene.txt"
        reference = { command = ["povray_ref", "{scene}", "{output}"], label = "POV-Ray" }
        [variant.d4]
        max-depth = 4
        [variant.d8]
        max-depth = 8
        [budget]
        spp = [1]
    """))
    refs = e.reference_jobs()
    assert sorted(r.variant for r in refs) == ["d4", "d8"]
    assert ["--max-depth", "4"] == e.reference_for(e.scenes[0], "d4")[1].render_args[:2]
    kind, argv = e.reference_for(e.scenes[1], "d4")
    assert kind == "command" and argv[0] == "povray_ref" and e.scenes[1].reference.label == "POV-Ray"


@pytest.mark.parametrize("body, message", [
    ("[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\nspp=[1]\ncolour = 1\n", "unknown key 'colour'"),
    ("[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\n", "give 'spp' and/or 'seconds'"),
    ("[[scene]]\nfile='scene.txt'\n[variant.a]\nspp = 4\n[budget]\nspp=[1]\n", "set by the runner"),
    ("[[scene]]\nfile='scene.txt'\n[variant.'a b']\n[budget]\nspp=[1]\n", "no spaces"),
    ("[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\nspp=[0]\n", "positive integer"),
    ("[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\nspp=[2, 2]\n", "repeat"),
    ("[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\nspp=[1]\nseeds=[-1]\n", "seeds"),
    ("[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\nspp=[1]\nseeds=2147483648\n", "at most 10000"),
    ("[[scene]]\nfile='scene.txt'\nreference={seed=3}\n[variant.a]\n[budget]\nspp=[1]\n", "needs 'spp'"),
    ("[[scene]]\nfile='scene.txt'\nreference={command=['x']}\n[variant.a]\n[budget]\nspp=[1]\n", "{output}"),
    ("[[scene]]\nfile='scene.txt'\n[variant.a]\nres=[1]\n[budget]\nspp=[1]\n", "string, number or boolean"),
    ("baseline='zz'\n[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\nspp=[1]\n", "not a variant"),
    ("[variant.a]\n[budget]\nspp=[1]\n", "missing key 'scene'"),
    ("output='%s'\n[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\nspp=[1]\n" % ("a" * 256),
     "a path component of 256 bytes"),
    ("[[scene]]\nfile='scene.txt'\n[variant.%s]\n[budget]\nspp=[1]\n" % ("v" * 101), "a name of 101"),
    ("[[scene]]\nfile='scene.txt'\n[variant.a]\n[budget]\nspp=[1\n", "exp.toml"),
])
def test_errors_name_the_problem(tmp_path, body, message):
    path = write_experiment(str(tmp_path), body)
    with pytest.raises(experiment_file.ExperimentError) as e:
        experiment_file.load(path)
    assert message in str(e.value)
