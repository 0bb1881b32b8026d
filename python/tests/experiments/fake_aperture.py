#!/usr/bin/python3
"""A stand-in for `aperture render` in the runner's tests: writes an EXR with OpenImageIO (a
fixed gradient image, 8x8 unless --res, plus Gaussian noise of variance 0.04/spp; 20% darker
with --integrator direct, a biased variant; with --sampler other than independent no variance
layer, as the renderer) and a stats JSON with the renderer's keys.
Environment: FAKE_LOG (append one JSON line per call), FAKE_FAIL_SEED (exit 1 for that seed),
FAKE_SLEEP (seconds to sleep before writing). With --dry-run (what the runner calls first for
every distinct command) it writes and logs nothing and exits 0."""
import json
import math
import os
import random
import sys
import time


def main(argv):
    assert argv[0] == "render", argv
    scene = argv[1]
    opts, i = {}, 2
    while i < len(argv):
        a = argv[i]
        if a in ("--quiet", "--validate", "--strict", "--dry-run"):
            opts[a] = True
            i += 1
        elif a == "-o":
            opts.setdefault("-o", []).append(argv[i + 1])
            i += 2
        else:
            opts[a] = argv[i + 1]
            i += 2
    if "--dry-run" in opts:
        return 0  # before the imports below: OpenImageIO's costs seconds on a loaded machine
    import numpy as np

    from aperture_tools import images
    seed = int(opts.get("--seed", 0))
    spp = int(opts.get("--spp", 16))
    if "--time-limit" in opts:
        spp = min(spp, max(1, int(float(opts["--time-limit"]) * 400)))  # a device of 400 spp/s
    if os.environ.get("FAKE_LOG"):
        with open(os.environ["FAKE_LOG"], "a") as f:
            f.write(json.dumps({"argv": argv, "pid": os.getpid(), "start": time.time()}) + "\n")
    if os.environ.get("FAKE_SLEEP"):
        time.sleep(float(os.environ["FAKE_SLEEP"]))
    if os.environ.get("FAKE_FAIL_SEED") and int(os.environ["FAKE_FAIL_SEED"]) == seed and spp < 1000:
        print("fake: failing on purpose", file=sys.stderr)
        return 1
    w = h = 8
    if "--res" in opts:
        w, h = (int(v) for v in opts["--res"].split("x"))
    scale = 0.8 if opts.get("--integrator") == "direct" else 1.0
    rng = random.Random(seed * 7919 + spp)
    sigma = math.sqrt(0.04 / spp)
    ch = {c: [] for c in ("R", "G", "B")}
    for y in range(h):
        for x in range(w):
            truth = (0.2 + 0.6 * x / w, 0.3 + 0.5 * y / h, 0.5)
            for c, t in zip("RGB", truth):
                ch[c].append(t * scale + rng.gauss(0.0, sigma))
    rgb = np.stack([np.reshape(ch[c], (h, w)) for c in "RGB"], axis=2)
    for out in opts["-o"]:
        tmp = out + ".tmp.exr"
        sampler = opts.get("--sampler", "independent")
        attrs = {"aperture:spp": spp, "aperture:seed": seed, "aperture:sampler": sampler}
        if sampler == "independent":
            images.write_exr(tmp, rgb, np.full(rgb.shape, 0.04 / spp), attrs)
        else:  # as the renderer: no variance layer, and why
            attrs["aperture:variance"] = "omitted: under the %s sampler the samples of a pixel are " \
                                         "not independent" % sampler
            images.write_exr(tmp, rgb, None, attrs)
        os.replace(tmp, out)
    seconds = spp / 400.0 * (2.0 if opts.get("--integrator", "path") == "path" else 1.0)
    stats = {"scene": scene, "frame": 0, "width": w, "height": h, "device": "fake device", "seed": seed,
             "max_depth": int(opts.get("--max-depth", 8)), "integrator": opts.get("--integrator", "path"),
             "spp": spp, "seconds": seconds, "samples_per_second": w * h * spp / seconds,
             "rays": 0, "nonfinite_samples": 0, "interrupted": False}
    with open(opts["--stats"], "w") as f:
        json.dump(stats, f)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
