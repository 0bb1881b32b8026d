"""Every shipped scene converts (POV-Ray both modes, Mitsuba), and POV-Ray renders each .pov
at a tiny size without error."""
import glob
import os
import subprocess

import pytest

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools import povray_reference

SCENES = sorted(glob.glob(os.path.join(ROOT, "scenes", "*.txt")) +
                glob.glob(os.path.join(ROOT, "scenes", "validation", "*.txt")))


def test_shipped_scenes_found():
    assert len(SCENES) >= 2, "found %d shipped scenes" % len(SCENES)


@pytest.mark.parametrize("scene", SCENES, ids=lambda p: os.path.relpath(p, os.path.join(ROOT, "scenes")))
def test_scene_converts_and_renders_in_povray(scene, aperture_binary, tmp_path):
    name = os.path.splitext(os.path.basename(scene))[0]
    for mode in ("direct", "gi"):
        pov = str(tmp_path / ("%s-%s.pov" % (name, mode)))
        # Tiny and cheap: the point is that POV-Ray parses and renders what we write.
        r = subprocess.run([aperture_binary, "convert", scene, "--to", "pov", "--mode", mode, "-o", pov,
                            "--res", "16x12", "--spp", "16", "--light-samples", "2",
                            "--radiosity", "20,1.8,0.08", "--max-depth", "3", "--quiet"],
                           capture_output=True, text=True)
        assert r.returncode == 0 and os.path.exists(pov), "%s converts (%s): %s" % (name, mode, r.stderr.strip())
        povray_reference.render_povray(pov, pov[:-4] + ".exr", 16, 12, 2)
        assert os.path.getsize(pov[:-4] + ".exr") > 0, "%s renders in POV-Ray (%s)" % (name, mode)
    xml = str(tmp_path / (name + ".xml"))
    r = subprocess.run([aperture_binary, "convert", scene, "--to", "mitsuba", "-o", xml, "--quiet"],
                       capture_output=True, text=True)
    assert r.returncode == 0 and os.path.exists(xml), "%s converts (mitsuba): %s" % (name, r.stderr.strip())
