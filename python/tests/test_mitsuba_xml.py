#!/usr/bin/python3
"""The Mitsuba 3 XML that `aperture convert --to mitsuba` writes for every shipped scene (and for
a scene using every material feature) is well formed and uses only plugin and parameter names
that exist in Mitsuba 3.

Source of the names: the `.. pluginparameters::` tables at the top of each plugin's source in
mitsuba-renderer/mitsuba3 (rendered at https://mitsuba.readthedocs.io/en/stable/src/generated/):
  src/integrators/path.cpp, volpath.cpp,       max_depth (integer)
  volpathmis.cpp
  src/sensors/perspective.cpp, thinlens.cpp    fov, fov_axis, to_world; thinlens adds
                                               aperture_radius, focus_distance, near_clip
  src/samplers/independent.cpp                 sample_count, seed
  src/films/hdrfilm.cpp                        width, height, pixel_format, file_format,
                                               component_format; nested rfilter
  src/rfilters/box.cpp                         (no parameters)
  src/bsdfs/diffuse.cpp                        reflectance
  src/bsdfs/conductor.cpp                      material ("none" = 100% reflecting), specular_reflectance
  src/bsdfs/roughconductor.cpp                 material, distribution, alpha, specular_reflectance
  src/bsdfs/dielectric.cpp                     int_ior, ext_ior
  src/bsdfs/roughdielectric.cpp                distribution, alpha, int_ior, ext_ior
  src/bsdfs/blendbsdf.cpp                      weight; two nested BSDFs
  src/bsdfs/twosided.cpp                       one nested BSDF
  src/shapes/cube.cpp                          to_world, flip_normals (every shape)
  src/shapes/sphere.cpp                        center, radius, to_world
  src/shapes/obj.cpp                           filename, face_normals, to_world
  src/emitters/area.cpp                        radiance
  src/media/homogeneous.cpp                    sigma_t, albedo, scale (phase: isotropic by default)
  shapes take <ref name="interior"> for a medium (docs "Participating media");
  <default name= value=> declares a $parameter (docs "Scene file format").

When Mitsuba 3 is found ($APERTURE_MITSUBA, else ../shared/tools/mitsuba3/mitsuba.sh beside
the checkout), every XML is also rendered at 8x8, 4 spp through its parameters (`-D spp=4 -D
resx=8 -D resy=8`): it must load, and no pixel may be NaN or negative (the upstream sample's
medium once failed to load, a zero ABSCOEFF channel once gave NaN); and the parameters' defaults
are the converted values. Without a Mitsuba that starts, those tests report SKIPPED with the
reason.
"""
import glob
import os
import re
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools.images import read_pfm
from aperture_tools.references.mitsuba_install import usable_launcher
PLUGINS = {
    "integrator": {"path": {"max_depth"}, "volpath": {"max_depth"}, "volpathmis": {"max_depth"}},
    "sensor": {"perspective": {"fov", "fov_axis", "to_world"},
               "thinlens": {"fov", "fov_axis", "to_world", "aperture_radius", "focus_distance", "near_clip"}},
    "sampler": {"independent": {"sample_count", "seed"}},
    "film": {"hdrfilm": {"width", "height", "pixel_format", "file_format", "component_format"}},
    "rfilter": {"box": set()},
    "bsdf": {"diffuse": {"reflectance"}, "conductor": {"material", "specular_reflectance"},
             "roughconductor": {"material", "distribution", "alpha", "specular_reflectance"},
             "dielectric": {"int_ior", "ext_ior"},
             "roughdielectric": {"distribution", "alpha", "int_ior", "ext_ior"}, "blendbsdf": {"weight"}, "twosided": set()},
    "shape": {"cube": {"to_world", "flip_normals"}, "sphere": {"center", "radius", "to_world", "flip_normals"},
              "obj": {"filename", "face_normals", "to_world", "flip_normals"}},
    "emitter": {"area": {"radiance"}},
    "medium": {"homogeneous": {"sigma_t", "albedo", "scale"}},
}
VALUE_TAGS = {"integer", "float", "string", "boolean", "rgb", "point", "transform"}

def walk(elem, where, check):
    for child in elem:
        tag = child.tag
        if tag in PLUGINS:
            kind = child.get("type")
            check(kind in PLUGINS[tag], "%s: unknown %s plugin '%s'" % (where, tag, kind))
            allowed = PLUGINS[tag].get(kind, set())
            for p in child:
                if p.tag in VALUE_TAGS:
                    check(p.get("name") in allowed, "%s: %s '%s' has no parameter '%s'" % (where, tag, kind, p.get("name")))
                elif p.tag == "ref":
                    check(p.get("name") in (None, "interior", "exterior"), "%s: bad ref %s" % (where, p.attrib))
            if tag == "bsdf" and kind == "blendbsdf":
                check(len(child.findall("bsdf")) == 2, "%s: blendbsdf needs two nested BSDFs" % where)
                w = float(child.find("float[@name='weight']").get("value"))
                check(0.0 <= w <= 1.0, "%s: blend weight %g outside [0, 1]" % (where, w))
            if tag == "bsdf" and kind == "twosided":
                check(len(child.findall("bsdf")) == 1, "%s: twosided needs one nested BSDF" % where)
            walk(child, where, check)
        elif tag in VALUE_TAGS or tag in ("ref", "lookat", "matrix", "default"):
            continue
        else:
            check(False, "%s: unexpected element <%s>" % (where, tag))


FEATURES = """MATERIAL 0
RGB .3 .3 .3
SPECEX 20
SPECRGB .3 .3 .3
REFL .2
REFR .3
REFRIOR 1.5
SCATTER 1
ABSCOEFF .1 .2 .3
RSCTCOEFF 2
EMITTANCE 0

MATERIAL 1
RGB 1 1 1
SPECEX 0
SPECRGB 1 1 1
REFL 0
REFR 0
REFRIOR 0
SCATTER 0
ABSCOEFF 0 0 0
RSCTCOEFF 0
EMITTANCE 5

MATERIAL 2
RGB 0 0 0
SPECEX 0
SPECRGB 1 1 1
REFL 0
REFR 1
REFRIOR 1.5
SCATTER 0
ABSCOEFF 0 1 2
RSCTCOEFF 0
EMITTANCE 0

CAMERA
RES 32 24
FOVY 30
ITERATIONS 4
FILE f.png
frame 0
EYE 0 0 8
VIEW 0 0 -1
UP 0 1 0
DOF 8
APERATURE 30

OBJECT 0
sphere
material 0
frame 0
TRANS 0 0 0
ROTAT 0 0 0
SCALE 2 1 1

OBJECT 1
cube
material 1
frame 0
TRANS 0 3 0
ROTAT 0 30 0
SCALE 1 .1 1

OBJECT 2
sphere
material 2
frame 0
TRANS 1.5 0 1
ROTAT 0 0 0
SCALE 1 1 1
"""

def find_mitsuba():
    """The Mitsuba 3 launcher, or None (and why) when there is none or it cannot start."""
    env = os.environ.get("APERTURE_MITSUBA")
    p = env or os.path.join(ROOT, "..", "shared", "tools", "mitsuba3", "mitsuba.sh")
    if not os.path.exists(p):
        return None, "no Mitsuba 3 at %s (set APERTURE_MITSUBA to its mitsuba.sh)" % p
    p = usable_launcher(p)  # a copy that lost its symbolic links is repaired
    r = subprocess.run([p, "-h"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if "Mitsuba version" not in r.stdout:
        return None, "%s does not start: %s" % (p, r.stdout.strip()[-300:])
    return p, None


def render_check(mitsuba, xml):
    """Loads and renders xml at 8x8, 4 spp; returns an error message or None."""
    pfm = xml[:-4] + ".pfm"
    try:
        r = subprocess.run([mitsuba, "-t", "2", "-D", "file_format=pfm", "-D", "spp=4", "-D", "resx=8",
                            "-D", "resy=8", xml, "-o", pfm], capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return "mitsuba timed out"
    if r.returncode != 0 or not os.path.exists(pfm):
        return "mitsuba failed: " + (r.stdout + r.stderr)[-600:]
    values = read_pfm(pfm).rgb
    if values.shape[:2] != (8, 8):
        return "-D resx=8 -D resy=8 gave a %dx%d image" % (values.shape[1], values.shape[0])
    bad = int(np.count_nonzero(~(values >= 0.0)))  # NaN compares false
    return None if bad == 0 else "%d of %d values NaN or negative" % (bad, values.size)


@pytest.fixture(scope="module")
def converted(aperture_binary, tmp_path_factory):
    """{scene name: (XML path, convert's CompletedProcess)} for every shipped scene and the
    features scene."""
    tmp = str(tmp_path_factory.mktemp("mitsuba_xml"))
    features = os.path.join(tmp, "features.txt")
    with open(features, "w") as f:
        f.write(FEATURES)
    scenes = sorted(glob.glob(os.path.join(ROOT, "scenes", "*.txt")) +
                    glob.glob(os.path.join(ROOT, "scenes", "validation", "*.txt"))) + [features]
    out = {}
    for scene in scenes:
        xml = os.path.join(tmp, os.path.basename(scene) + ".xml")
        r = subprocess.run([aperture_binary, "convert", scene, "--to", "mitsuba", "-o", xml, "--quiet"],
                           capture_output=True, text=True)
        out[os.path.relpath(scene, ROOT) if scene != features else "features.txt"] = (xml, r)
    return out


def test_every_scene_converts_to_valid_mitsuba_xml(converted):
    failures = []

    def check(cond, msg):
        if not cond:
            failures.append(msg)

    for name, (xml, r) in converted.items():
        check(r.returncode == 0, "%s: convert failed: %s" % (name, r.stderr))
        if r.returncode != 0:
            continue
        try:
            root = ET.parse(xml).getroot()
        except ET.ParseError as e:
            check(False, "%s: not well formed: %s" % (xml, e))
            continue
        check(root.tag == "scene" and root.get("version", "").startswith("3."), "%s: <scene version=3.x>" % xml)
        walk(root, name, check)
        ids = {e.get("id") for e in root.iter() if e.get("id")}
        for ref in root.iter("ref"):
            check(ref.get("id") in ids, "%s: dangling ref %s" % (xml, ref.get("id")))
    assert len(converted) > 1, "no shipped scenes found under scenes/"
    assert not failures, "\n".join(failures)


def test_features_scene_uses_every_mitsuba_feature(converted):
    xml, r = converted["features.txt"]
    assert r.returncode == 0, r.stderr
    with open(xml) as f:
        text = f.read()
    missing = [n for n in ("thinlens", "volpath", "roughconductor", "homogeneous", "dielectric", "conductor")
               if n not in text]
    assert not missing, "the features scene's XML lacks " + ", ".join(missing)


def test_every_scene_renders_in_mitsuba(converted):
    mitsuba, missing = find_mitsuba()
    if mitsuba is None:
        pytest.skip("rendering in Mitsuba 3: " + missing)
    errors = []
    for name, (xml, r) in converted.items():
        if r.returncode != 0:
            errors.append("%s: convert failed" % name)
            continue
        error = render_check(mitsuba, xml)
        if error is not None:
            errors.append("%s: renders in Mitsuba 3: %s" % (name, error))
    assert not errors, "\n".join(errors)


def test_parameters_default_to_the_converted_values(aperture_binary, tmp_path):
    """`mitsuba x.xml` renders the converted size; -D resx/resy/spp override it (the film's
    size is the image's; the sample count shows in Mitsuba's log)."""
    mitsuba, missing = find_mitsuba()
    if mitsuba is None:
        pytest.skip("rendering in Mitsuba 3: " + missing)
    xml = str(tmp_path / "plane.xml")
    scene = os.path.join(ROOT, "scenes", "validation", "plane_cube_light.txt")
    subprocess.run([aperture_binary, "convert", scene, "--to", "mitsuba", "-o", xml, "--res", "12x6",
                    "--spp", "2", "--quiet"], check=True)
    for defines, size, spp in (([], (6, 12), 2), (["-D", "resx=5", "-D", "resy=3", "-D", "spp=3"], (3, 5), 3)):
        pfm = str(tmp_path / ("out%d.pfm" % len(defines)))
        r = subprocess.run([mitsuba, "-D", "file_format=pfm"] + defines + [xml, "-o", pfm],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stdout + r.stderr
        assert read_pfm(pfm).rgb.shape[:2] == size
        assert re.search(r"\b%d samples?\b|sample_count = %d|%d spp" % (spp, spp, spp), r.stdout + r.stderr), \
            (r.stdout + r.stderr)[-2000:]


def test_file_format_parameter_defaults_to_openexr(aperture_binary, tmp_path):
    """`$file_format` is a parameter too: without -D the film writes OpenEXR (no -t: this build's
    EXR writer hangs with an explicit thread count, ../shared/tools/mitsuba3/README.md), and
    -D file_format=pfm with the other overrides writes a PFM of the overridden size."""
    mitsuba, missing = find_mitsuba()
    if mitsuba is None:
        pytest.skip("rendering in Mitsuba 3: " + missing)
    xml = str(tmp_path / "plane.xml")
    scene = os.path.join(ROOT, "scenes", "validation", "plane_cube_light.txt")
    subprocess.run([aperture_binary, "convert", scene, "--to", "mitsuba", "-o", xml, "--res", "6x4",
                    "--spp", "2", "--quiet"], check=True)
    assert '<default name="file_format" value="openexr"/>' in open(xml).read()
    exr = str(tmp_path / "default.exr")
    r = subprocess.run([mitsuba, xml, "-o", exr], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    with open(exr, "rb") as f:
        assert f.read(4) == b"\x76\x2f\x31\x01", "not an OpenEXR file"
    pfm = str(tmp_path / "over.pfm")
    r = subprocess.run([mitsuba, "-t", "2", "-D", "file_format=pfm", "-D", "resx=3", "-D", "resy=2",
                        "-D", "spp=1", xml, "-o", pfm], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert read_pfm(pfm).rgb.shape[:2] == (2, 3)


def test_mitsuba_sphere_has_no_non_uniform_scale(tmp_path):
    """Why ellipsoids are a tessellated sphere in the converted XML: Mitsuba's sphere given a
    non-uniform to_world warns and keeps one radius (so it would render a sphere, not the
    ellipsoid). If a Mitsuba update ever accepts the scale, this fails and the converter can
    write the exact shape."""
    mitsuba, missing = find_mitsuba()
    if mitsuba is None:
        pytest.skip("rendering in Mitsuba 3: " + missing)
    xml = tmp_path / "ellipsoid.xml"
    xml.write_text("""<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="orthographic">
        <transform name="to_world"><scale x="1.2" y="1.2"/><lookat origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="4"/></sampler>
        <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="24"/>
            <string name="file_format" value="pfm"/><string name="pixel_format" value="rgb"/>
            <string name="component_format" value="float32"/><rfilter type="box"/></film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="sphere"><transform name="to_world"><scale x="1" y="0.5" z="0.25"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf></shape>
</scene>
""")
    pfm = str(tmp_path / "e.pfm")
    r = subprocess.run([mitsuba, "-t", "2", str(xml), "-o", pfm], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "non-uniform scaling" in r.stdout + r.stderr
    # The ellipsoid x in [-1, 1], y in [-0.5, 0.5] would cover pi * 0.5 / 2.4^2 = 27% of the
    # view; the sphere Mitsuba renders instead covers more than 40%.
    covered = float((read_pfm(pfm).rgb[..., 0] < 0.5).mean())
    assert covered > 0.4, covered


def test_branch_choice_meets_its_closed_form_only_with_rough_blended_lobes(aperture_binary, tmp_path):
    """scenes/validation/branch_choice.txt at max depth 1 is (0.3, 0, 0.45) in closed form (the
    scene's comment; Aperture holds it in AnalyticScenes.BranchChoiceFollowsReflAndRefr). Mitsuba
    3's blendbsdf of a delta lobe and a smooth one is biased: with the mirror a delta conductor
    it renders red about 0.205. The converter writes a mirror or glass beside a diffuse lobe as
    a rough conductor / dielectric of alpha 1e-4, and Mitsuba then meets the closed form. If a
    Mitsuba update fixes its blend, the second assertion fails: the delta lobes can return."""
    mitsuba, missing = find_mitsuba()
    if mitsuba is None:
        pytest.skip("rendering in Mitsuba 3: " + missing)
    xml = tmp_path / "branch.xml"
    scene = os.path.join(ROOT, "scenes", "validation", "branch_choice.txt")
    subprocess.run([aperture_binary, "convert", scene, "--to", "mitsuba", "-o", str(xml), "--res", "16x16",
                    "--spp", "256", "--max-depth", "1", "--quiet"], check=True)
    text = xml.read_text()
    assert '<bsdf type="roughconductor">' in text and '<float name="alpha" value="0.0001"/>' in text
    delta = tmp_path / "delta.xml"
    delta.write_text(re.sub(r'<bsdf type="roughconductor">\s*<string name="material" value="none"/>\s*'
                            r'<float name="alpha" value="0.0001"/>',
                            '<bsdf type="conductor"><string name="material" value="none"/>', text))
    assert '<bsdf type="conductor">' in delta.read_text()

    def mean(path):
        pfm = str(tmp_path / (path.stem + ".pfm"))
        r = subprocess.run([mitsuba, "-t", "2", "-D", "file_format=pfm", str(path), "-o", pfm],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stdout + r.stderr
        return read_pfm(pfm).rgb.reshape(-1, 3).mean(axis=0)

    # 65536 samples: the standard error of the red mean is about 0.002.
    converted = mean(xml)
    assert abs(converted[0] - 0.3) < 0.01 and abs(converted[2] - 0.45) < 0.01, converted
    biased = mean(delta)
    assert abs(biased[0] - 0.3) > 0.05, biased
