"""Mitsuba 3 as an independent reference for Aperture: convert, render R independent Mitsuba
runs (seeds 0..R-1), stack them into one EXR whose variance layer is the variance of their
mean, and optionally compare Aperture against it per pixel (Welch test, aperture-compare).

  python3 -m aperture_tools.references.mitsuba_reference SCENE --out DIR [--res WxH] [--spp N] [--runs R] [--max-depth D]
      [--threads T] [--half] [--compare] [--aperture-spp N] [--seed S]

Writes DIR/scene.xml (the converter's XML), DIR/mitsuba.exr (mean + variance, metadata: tool,
version, command, spp, runs, date) and, with --compare, DIR/aperture.exr and
DIR/summary.json. Mitsuba is $APERTURE_MITSUBA, else ../shared/tools/mitsuba3/mitsuba.sh
beside the checkout. Mitsuba writes PFM here (-D file_format=pfm): the EXR writer of the
shared build hangs (converters/README.md); stack_runs turns the runs into the EXR.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools.references import stack_runs
from aperture_tools.references.mitsuba_install import usable_launcher


def default_binary(name):
    for sub in ("", "tracer/cli", "apps", "validation", "converters"):
        p = os.path.join(ROOT, "build", sub, name)
        if os.path.exists(p):
            return p
    return name


def find_mitsuba():
    env = os.environ.get("APERTURE_MITSUBA")
    if env:
        return usable_launcher(env)
    return usable_launcher(
        os.path.normpath(os.path.join(ROOT, "..", "shared", "tools", "mitsuba3", "mitsuba.sh")))


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    if r.returncode != 0:
        raise RuntimeError("command failed (%d): %s\n%s" % (r.returncode, " ".join(cmd), r.stdout[-3000:]))
    return r.stdout


def mitsuba_version(mitsuba):
    r = subprocess.run([mitsuba, "-h"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    m = re.search(r"Mitsuba version (\S+ \([^)]*\))", r.stdout)
    return "Mitsuba " + (m.group(1) if m else "unknown")


def render_reference(args, width, height, mitsuba):
    xml = os.path.join(args.out, "scene.xml")
    convert = [args.aperture, "convert", args.scene, "--to", "mitsuba", "-o", xml, "--res",
               "%dx%d" % (width, height), "--spp", str(args.spp), "--max-depth", str(args.max_depth), "--quiet"]
    run(convert)
    runs, seconds = [], 0.0
    for seed in range(args.runs):
        pfm = os.path.join(args.out, "run%d.pfm" % seed)
        cmd = [mitsuba, "-t", str(args.threads), "-D", "file_format=pfm", "-D", "seed=%d" % seed, xml, "-o", pfm]
        start = time.monotonic()
        log = run(cmd, timeout=3600)
        seconds += time.monotonic() - start
        if not os.path.exists(pfm):
            raise RuntimeError("mitsuba wrote no image:\n" + log[-3000:])
        runs.append(pfm)
    exr = os.path.join(args.out, "mitsuba.exr")
    command = "aperture convert SCENE --to mitsuba --res %dx%d --spp %d --max-depth %d; mitsuba -t %d " \
              "-D file_format=pfm -D seed=0..%d scene.xml" % (width, height, args.spp, args.max_depth,
                                                               args.threads, args.runs - 1)
    meta = {"reference:tool": mitsuba_version(mitsuba), "reference:command": command,
            "reference:scene": os.path.relpath(os.path.abspath(args.scene), ROOT),
            "reference:spp_per_run": str(args.spp), "reference:max_depth": str(args.max_depth),
            "reference:date": time.strftime("%Y-%m-%d")}
    stack_runs.stack_files(exr, runs, args.half, meta)
    for r in runs:
        os.remove(r)
    return exr, seconds, meta


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m aperture_tools.references.mitsuba_reference", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("--out", required=True)
    ap.add_argument("--res", default="64x64")
    ap.add_argument("--spp", type=int, default=256, help="samples per pixel of each Mitsuba run")
    ap.add_argument("--runs", type=int, default=8, help="independent Mitsuba runs (seeds 0..R-1)")
    ap.add_argument("--max-depth", type=int, default=8)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--half", action="store_true", help="store the EXR as half float")
    ap.add_argument("--compare", action="store_true", help="render Aperture and run aperture-compare")
    ap.add_argument("--aperture-spp", type=int, default=1024)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--aperture", default=default_binary("aperture"))
    ap.add_argument("--compare-binary", default=default_binary("aperture-compare"))
    ap.add_argument("--mitsuba", default=find_mitsuba())
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    width, height = map(int, args.res.split("x"))
    exr, mitsuba_seconds, meta = render_reference(args, width, height, args.mitsuba)
    summary = {"scene": args.scene, "res": args.res, "mitsuba_spp_per_run": args.spp, "runs": args.runs,
               "max_depth": args.max_depth, "mitsuba_seconds": round(mitsuba_seconds, 2), **meta}
    status = 0
    if args.compare:
        ap_exr = os.path.join(args.out, "aperture.exr")
        stats = os.path.join(args.out, "aperture.json")
        start = time.monotonic()
        run([args.aperture, "render", args.scene, "--res", args.res, "--spp", str(args.aperture_spp),
             "--max-depth", str(args.max_depth), "--seed", str(args.seed), "-o", ap_exr, "--stats", stats, "--quiet"])
        summary["aperture_seconds"] = round(time.monotonic() - start, 2)
        summary["aperture_spp"] = args.aperture_spp
        summary["aperture_device"] = json.load(open(stats)).get("device", "?")
        r = subprocess.run([args.compare_binary, ap_exr, exr, "--out-dir", os.path.join(args.out, "compare")],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        summary["compare_output"] = r.stdout
        summary["pass"] = r.returncode == 0
        status = r.returncode
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print(json.dumps({k: v for k, v in summary.items() if k != "compare_output"}, indent=2))
    if args.compare:
        print(summary["compare_output"])
    return status


if __name__ == "__main__":
    sys.exit(main())
