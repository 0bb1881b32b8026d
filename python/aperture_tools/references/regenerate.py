"""Regenerates the stored references of validation/references/ with Mitsuba 3 and rewrites
manifest.txt (the CTest `stored_references` reads it).

  PYTHONPATH=python python3 -m aperture_tools.references.regenerate [--only NAME,...] [--threads T]

Each reference: `aperture convert --to mitsuba` at the listed size and depth, RUNS independent
Mitsuba runs (seeds 0..RUNS-1) of SPP samples each, stacked into NAME.exr (float: mean and the
variance of the mean, so the reference's own noise is part of every test's tolerance; half
floats flushed variances below 6e-8 to 0, 19% of plane_sphere_light's pixel-channels, which
then counted as exact).
Mitsuba is $APERTURE_MITSUBA, else ../shared/tools/mitsuba3/mitsuba.sh beside the checkout.
"""
import argparse
import os
import shutil
import sys
import tempfile

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools.references import mitsuba_reference

# The stored EXRs, manifest.txt and the CTest stay with the validation sources.
REFERENCES_DIR = os.path.join(ROOT, "validation", "references")

# name, scene (from the repository root), resolution, max depth, what it covers.
# Aperture's spp in the CTest is CHECK_SPP; the Mitsuba side is SPP x RUNS.
SPP, RUNS, CHECK_SPP = 128, 16, 512
REFERENCES = [
    ("plane_cube_light", "scenes/validation/plane_cube_light.txt", "32x32", 8, "diffuse, box emitter"),
    ("plane_sphere_light", "scenes/validation/plane_sphere_light.txt", "32x32", 8, "diffuse, sphere emitter"),
    ("plane_two_lights", "scenes/validation/plane_two_lights.txt", "32x32", 8, "two emitters (light selection)"),
    ("inside_sphere_light", "scenes/validation/inside_sphere_light.txt", "32x32", 8, "multiple diffuse bounces"),
    ("furnace_glass", "scenes/validation/furnace_glass.txt", "32x32", 64, "glass, total internal reflection"),
    ("furnace_mixture", "scenes/validation/furnace_mixture.txt", "32x32", 8,
     "mirror + glass + diffuse mixture, ellipsoid"),
    ("sample_scene", "scenes/sampleScene.txt", "48x48", 8,
     "diffuse spheres and walls, cube emitter through the ceiling (its absorbing glass is worn by no object)"),
    ("absorbing_glass_sphere", "validation/references/scenes/absorbing_glass_sphere.txt", "32x32", 8,
     "absorbing glass sphere (ABSCOEFF .02 5.1 5.7, chromatic: volpathmis) in the sample box"),
    ("sss_sphere", "validation/references/scenes/sss_sphere.txt", "32x32", 8, "scattering medium (SSS)"),
    ("mesh_diffuse", "validation/references/scenes/mesh_diffuse.txt", "32x32", 8, "OBJ meshes, cube emitter"),
    ("mesh_scene", "scenes/meshes/meshScene.txt", "48x48", 8,
     "OBJ meshes, absorbing glass gem (chromatic medium: volpathmis)"),
    ("dof_far_focus", "validation/references/scenes/dof_far_focus.txt", "32x32", 8,
     "depth of field: lens disk, radius, rays from the image plane (focus at 1e5, not the focus distance)"),
    ("furnace_diffuse", "scenes/validation/furnace_diffuse.txt", "32x32", 8,
     "diffuse sphere in an emitting box around the camera (inward emission)"),
    ("furnace_mirror", "scenes/validation/furnace_mirror.txt", "32x32", 8, "mirror (exact 1 in both)"),
    ("absorbing_slab", "scenes/validation/absorbing_slab.txt", "32x32", 8,
     "absorbing glass slabs (the gem's ABSCOEFF, chromatic: volpathmis)"),
    ("two_sided_mesh_light", "validation/references/scenes/two_sided_mesh_light.txt", "32x32", 8,
     "open emissive OBJ mesh seen from behind (both sides emit: a back-face copy in Mitsuba)"),
]
# References other tests read directly (validation/stress/stress_test.cpp, the scenes of
# scenes/stress/; tracer/renderers/megakernel/medium_test.cpp), not listed in manifest.txt:
# name, scene, resolution, max depth.
STRESS = [
    # tracer/renderers/megakernel/medium_test.cpp's upstream SSS scene (16x16, depth 16).
    # 4 x the samples: its image mean must resolve 2% (noisy scattering).
    ("pr13_sss", "scenes/upstream/pr13-sampleSceneSSS.txt", "16x16", 16, 4 * SPP),
    ("stress_glass_ior_4", "scenes/stress/glass_ior_4.txt", "24x24", 8),
    ("stress_tir_trap", "scenes/stress/tir_trap.txt", "24x24", 8),
    ("stress_nested_glass", "scenes/stress/nested_glass.txt", "24x24", 8),
    ("stress_thin_slab_1e-6", "scenes/stress/thin_slab_1e-6.txt", "24x24", 8),
    ("stress_grazing_camera", "scenes/stress/grazing_camera.txt", "24x24", 8),
    ("stress_glass_ior_1.0001", "scenes/stress/glass_ior_1.0001.txt", "24x24", 8),
]


def render_one(name, scene, res, depth, threads, spp=SPP):
    with tempfile.TemporaryDirectory() as tmp:
        opts = argparse.Namespace(
            scene=os.path.join(ROOT, scene), out=tmp, spp=spp, runs=RUNS, max_depth=depth,
            threads=threads, half=False, aperture=mitsuba_reference.default_binary("aperture"))
        width, height = map(int, res.split("x"))
        exr, seconds, meta = mitsuba_reference.render_reference(
            opts, width, height, mitsuba_reference.find_mitsuba())
        shutil.copy(exr, os.path.join(REFERENCES_DIR, name + ".exr"))
    print("%s: %.1f s of Mitsuba" % (name, seconds), flush=True)
    return meta


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m aperture_tools.references.regenerate", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default="")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args(argv)
    only = set(filter(None, args.only.split(",")))
    manifest = os.path.join(REFERENCES_DIR, "manifest.txt")
    old = {}
    if os.path.exists(manifest):
        for line in open(manifest):
            if line.strip() and not line.startswith("#"):
                old[line.split("|")[0].strip()] = line.rstrip("\n")
    lines = []
    for name, scene, res, depth, *spp in STRESS:
        if only and name not in only:
            continue
        render_one(name, scene, res, depth, args.threads, spp[0] if spp else SPP)
    for name, scene, res, depth, covers in REFERENCES:
        if only and name not in only:
            if name in old:
                lines.append(old[name])
            continue
        meta = render_one(name, scene, res, depth, args.threads)
        lines.append(" | ".join([name, scene, res, str(depth), str(CHECK_SPP), "%d x %d" % (SPP, RUNS),
                                 meta["reference:tool"], meta["reference:command"], meta["reference:date"], covers]))
    with open(manifest, "w") as f:
        f.write("# Stored references (validation/references/README.md). Written by aperture_tools.references.regenerate.\n"
                "# name | scene | resolution | max depth | Aperture spp in the CTest | reference spp per run x runs"
                " | tool and version | command | date | covers\n")
        f.write("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
