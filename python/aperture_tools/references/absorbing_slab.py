"""The closed form of scenes/validation/absorbing_slab.txt (an absorbing glass slab in front of a
uniform emitter of radiance 1) and the image means of renders against it: a third opinion where
two renderers disagree on absorbing glass.

  python3 -m aperture_tools.references.absorbing_slab IMAGE.exr [IMAGE.exr ...]

Prints, per image and slab (the left and right halves), the mean per channel, the closed form's mean over the same pixels and their
ratio with its standard error (from the variance layer where the image has one). The C++ test
(validation/analytic_scenes_test.cpp, AbsorbingGlassSlabIsItsClosedForm) does the per-pixel
check of Aperture; this is for any renderer's EXR (Mitsuba's stacked runs).
"""
import math
import sys

import numpy as np

from aperture_tools import images

# The scene file's numbers (scenes/validation/absorbing_slab.txt).
IOR = 2.2
SIGMA_A = np.array([0.02, 5.1, 5.7])
THICKNESS_LEFT, THICKNESS_RIGHT = 0.2, 2.0  # x < 0 and x > 0 of the camera's plane
FOVY_DEG = 3.0


def fresnel_unpolarized(cos_i, eta):
    """Unpolarized Fresnel reflectance of a dielectric (ior ratio eta), from the outside."""
    sin_t2 = (1.0 - cos_i * cos_i) / (eta * eta)
    cos_t = math.sqrt(1.0 - sin_t2)
    rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t)
    rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t)
    return 0.5 * (rs * rs + rp * rp), cos_t


def slab_transmittance(cos_i, thickness, sigma_a=SIGMA_A, eta=IOR):
    """T = (1 - R)^2 tau / (1 - R^2 tau^2), tau = exp(-sigma_a d / cos theta_t): every internal
    reflection summed (the geometric series)."""
    r, cos_t = fresnel_unpolarized(cos_i, eta)
    tau = np.exp(-sigma_a * thickness / cos_t)
    return (1.0 - r) ** 2 * tau / (1.0 - r * r * tau * tau)


def closed_form_image(width, height, fovy_deg=FOVY_DEG, sub=4):
    """The pixel means through the camera's box filter (view along -z, pinhole)."""
    tan_y = math.tan(math.radians(fovy_deg))
    tan_x = tan_y * width / height
    img = np.zeros((height, width, 3))
    for y in range(height):
        for x in range(width):
            acc = np.zeros(3)
            for j in range(sub):
                for i in range(sub):
                    u = (2.0 * (x + (i + 0.5) / sub) / width - 1.0) * tan_x
                    v = (1.0 - 2.0 * (y + (j + 0.5) / sub) / height) * tan_y
                    d = THICKNESS_LEFT if u < 0 else THICKNESS_RIGHT
                    acc += slab_transmittance(1.0 / math.sqrt(1.0 + u * u + v * v), d)
            img[y, x] = acc / (sub * sub)
    return img


def compare(path):
    im = images.read_exr(path)
    exact = closed_form_image(im.width, im.height)
    rows = []
    half = im.width // 2
    for label, cols in (("thin (0.2)", slice(0, half)), ("thick (2)", slice(half, im.width))):
        part = im.rgb[:, cols].reshape(-1, 3)
        mean, ref = part.mean(axis=0), exact[:, cols].reshape(-1, 3).mean(axis=0)
        row = {"image": path, "slab": label, "mean": mean.tolist(), "closed_form": ref.tolist(),
               "ratio": (mean / ref).tolist()}
        if im.variance is not None:
            se = np.sqrt(im.variance[:, cols].reshape(-1, 3).sum(axis=0)) / len(part)
            row["ratio_se"] = (se / ref).tolist()
            row["z"] = ((mean - ref) / se).tolist()
        rows.append(row)
    return rows


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv:
        print(__doc__)
        return 2
    for path in argv:
        for row in compare(path):
            print(path, row["slab"])
            for key in ("mean", "closed_form", "ratio", "ratio_se", "z"):
                if key in row:
                    print("  %-12s %s" % (key, " ".join("%.5g" % v for v in row[key])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
