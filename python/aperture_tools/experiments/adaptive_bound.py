"""The most an allocation of samples by per-pixel variance could gain in relMSE on a scene,
read from a long render's variance layer: what --adaptive could reach with exact variances and
no pilot to pay for, per pixel and per square tile (the megakernel's allocation is per 8x8 tile).

  python3 -m aperture_tools.experiments.adaptive_bound REF.exr --spp N [--tiles 1,8]

With a_i = sum_c spp * variance_c / (mean_c^2 + eps) (each pixel's relative variance of one
sample; eps is relMSE's), uniform sampling at n per pixel gives relMSE mean(a) / (3 n) and
n_i ~ sqrt(a_i) gives mean(sqrt(a))^2 / (3 n); the gain is their quotient (>= 1 by Cauchy-Schwarz).
For tiles, a_i is averaged over each tile first (pixels past the last whole tile are left out).
Exit status: 0 done, 1 no variance layer, 2 bad usage."""
import argparse
import sys

import numpy as np

from .. import image_metrics
from .time_to_error import read_exr


def relative_variance(rgb, variance, spp):
    """Per pixel: the relative variance of one sample, summed over the channels."""
    per_sample = np.asarray(variance, np.float64) * spp
    mean = np.asarray(rgb, np.float64)
    return (per_sample / (mean * mean + image_metrics.REL_MSE_EPSILON)).sum(axis=2)


def _tile_roots(a, tile):
    h, w = a.shape[0] // tile * tile, a.shape[1] // tile * tile
    a = a[:h, :w]
    return a, np.sqrt(a.reshape(h // tile, tile, w // tile, tile).mean(axis=(1, 3)))


def gain(a, tile=1):
    """relMSE of uniform sampling over that of sampling each tile by sqrt(its mean a)."""
    a, root = _tile_roots(a, tile)
    if root.mean() == 0:
        return 1.0
    return float(a.mean() / root.mean() ** 2)


def largest_count(a, tile=1):
    """The largest tile's count in that allocation, over the mean count (no cap, no floor)."""
    _, root = _tile_roots(a, tile)
    return float(root.max() / root.mean()) if root.mean() > 0 else 1.0


def main(argv=None):
    p = argparse.ArgumentParser(prog="adaptive_bound", description=__doc__.split("\n\n")[0])
    p.add_argument("exr")
    p.add_argument("--spp", type=int, required=True, help="samples per pixel of that render")
    p.add_argument("--tiles", default="1,8", help="comma-separated tile sides")
    args = p.parse_args(argv)
    try:
        tiles = [int(t) for t in args.tiles.split(",") if t]
    except ValueError:
        p.error("--tiles: comma-separated integers, got %r" % args.tiles)
    if args.spp <= 0 or not tiles or min(tiles) <= 0:
        p.error("--spp and --tiles must be positive")
    rgb, variance = read_exr(args.exr)
    if variance is None:
        print("adaptive_bound: %s has no variance layer" % args.exr, file=sys.stderr)
        return 1
    a = relative_variance(rgb, variance, args.spp)
    q = np.percentile(a, [50, 90, 99])
    print("relative variance of a sample per pixel: median %.3g, 90th percentile %.3g, 99th %.3g" % tuple(q))
    for t in tiles:
        print("tile %dx%d: relMSE gain at most %.3f; largest count %.2fx the mean" % (
            t, t, gain(a, t), largest_count(a, t)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
