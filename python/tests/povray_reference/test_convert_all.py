#!/usr/bin/python3
"""Every shipped scene converts (POV-Ray both modes, Mitsuba), and POV-Ray renders each .pov
at a tiny size without error."""
import glob
import os
import subprocess

from test_util import ROOT, Scratch, binaries, check, finish
import povray_reference

aperture, _ = binaries()
scenes = sorted(glob.glob(os.path.join(ROOT, "scenes", "*.txt")) +
                glob.glob(os.path.join(ROOT, "scenes", "validation", "*.txt")))
check(len(scenes) >= 2, "found %d shipped scenes" % len(scenes))
with Scratch() as tmp:
    for scene in scenes:
        name = os.path.splitext(os.path.basename(scene))[0]
        for mode in ("direct", "gi"):
            pov = os.path.join(tmp, "%s-%s.pov" % (name, mode))
            # Tiny and cheap: the point is that POV-Ray parses and renders what we write.
            r = subprocess.run([aperture, "convert", scene, "--to", "pov", "--mode", mode, "-o", pov,
                                "--res", "16x12", "--spp", "16", "--light-samples", "2",
                                "--radiosity", "20,1.8,0.08", "--max-depth", "3", "--quiet"],
                               capture_output=True, text=True)
            check(r.returncode == 0 and os.path.exists(pov), "%s converts (%s): %s" % (name, mode, r.stderr.strip()))
            if r.returncode != 0:
                continue
            try:
                seconds, log = povray_reference.render_povray(pov, pov[:-4] + ".exr", 16, 12, 2)
                check(os.path.getsize(pov[:-4] + ".exr") > 0, "%s renders in POV-Ray (%s, %.1f s)" % (name, mode, seconds))
            except RuntimeError as e:
                check(False, "%s renders in POV-Ray (%s): %s" % (name, mode, e))
        xml = os.path.join(tmp, name + ".xml")
        r = subprocess.run([aperture, "convert", scene, "--to", "mitsuba", "-o", xml, "--quiet"],
                           capture_output=True, text=True)
        check(r.returncode == 0 and os.path.exists(xml), "%s converts (mitsuba): %s" % (name, r.stderr.strip()))
finish()
