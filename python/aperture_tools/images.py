"""The Python side's one image type, Image, and every image it reads or writes, through
OpenImageIO (python3-openimageio): Aperture's EXR files (float32 radiance + variance of the
mean) and any RGB EXR (POV-Ray's half float `+FE` output, a reference), Mitsuba's PFMs, the
sRGB PNGs of the reports. Validation-side only: the renderer never links OpenImageIO."""
import os

import numpy as np

# OpenImageIO, imported on the first file read or written (_require): its import costs seconds
# on a loaded machine, and rendering or computing metrics needs none of it.
oiio = None


class Image:
    """The one image type of the Python side: what read_exr and read_pfm return, what
    aperture.render returns and what image_metrics takes. A linear RGB image (H, W, 3)
    float64, optional variance of the per-pixel mean (same shape; None = exact or unknown, see
    image_metrics.missing_variance), samples per pixel (0 = unknown), the file's string
    attributes and, for a render, its stats (the --stats JSON as a dict). numpy sees its rgb
    (np.asarray(image)), so array code takes an Image as it is."""

    def __init__(self, rgb, variance=None, spp=0.0, attributes=None, stats=None):
        self.rgb = np.asarray(rgb, dtype=np.float64)
        self.variance = None if variance is None else np.asarray(variance, dtype=np.float64)
        self.spp = float(spp)
        self.attributes = dict(attributes or {})
        self.stats = dict(stats or {})

    @property
    def width(self):
        return self.rgb.shape[1]

    @property
    def height(self):
        return self.rgb.shape[0]

    @property
    def shape(self):
        return self.rgb.shape

    def __array__(self, dtype=None):
        return self.rgb if dtype is None else self.rgb.astype(dtype)

    def __repr__(self):
        return "Image(%dx%d, spp=%g, variance=%s)" % (
            self.width, self.height, self.spp, "yes" if self.variance is not None else "none")


def as_image(value):
    """value if it is an Image, else an Image of the array value (no variance, spp 0)."""
    return value if isinstance(value, Image) else Image(value)


def _require():
    global oiio
    if oiio is None:
        try:
            import OpenImageIO
        except ImportError:
            raise RuntimeError("python3-openimageio is not installed (apt-get install "
                               "python3-openimageio)") from None
        oiio = OpenImageIO


def _read_pixels(path, format, check=None):
    """(spec, pixels as an (H, W, C) array) of one image file through OpenImageIO; check(inp,
    spec) may raise before the pixels are read."""
    _require()
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        raise RuntimeError("cannot open %s: %s" % (path, oiio.geterror()))
    try:
        spec = inp.spec()
        if check:
            check(inp, spec)
        pixels = inp.read_image(format=format)
    finally:
        inp.close()
    if pixels is None:
        raise RuntimeError("cannot read %s" % path)
    return spec, np.asarray(pixels).reshape(spec.height, spec.width, spec.nchannels)


def read_exr(path):
    """An EXR as an Image: R, G, B (the first three channels, or grey, without them), the
    variance.R/G/B layer where present, aperture:spp and every attribute."""
    spec, pixels = _read_pixels(path, "float")
    pixels = pixels.astype(np.float64)
    names = list(spec.channelnames)
    attributes = {a.name: a.value for a in spec.extra_attribs}

    def channels(prefix):
        idx = []
        for c in "RGB":
            if prefix + c not in names:
                return None
            idx.append(names.index(prefix + c))
        return pixels[:, :, idx]

    rgb = channels("")
    if rgb is None:
        if spec.nchannels >= 3:
            rgb = pixels[:, :, :3]
        else:  # grey
            rgb = np.repeat(pixels[:, :, :1], 3, axis=2)
    variance = channels("variance.")
    try:
        spp = float(attributes.get("aperture:spp", 0) or 0)
    except (TypeError, ValueError):
        spp = 0.0
    return Image(rgb, variance, spp, attributes)


def read_pfm(path):
    """An RGB PFM (what Mitsuba 3 writes here) as an Image (no variance, spp 0; its float32
    values exact in rgb), rows top to bottom: PFM stores them bottom to top and OpenImageIO
    flips them on reading (checked in tests/references/test_stack_runs.py against a PFM written
    byte by byte)."""
    def is_rgb_pfm(inp, spec):
        if inp.format_name() != "pnm" or spec.nchannels != 3:
            raise RuntimeError("%s: not an RGB PFM" % path)

    return Image(_read_pixels(path, "float", is_rgb_pfm)[1].astype(np.float32))


def write_exr(path, rgb, variance=None, attributes=None, half=False):
    """R,G,B (+ variance.R/G/B), ZIP-compressed, float32 or (half=True) half float; the
    attributes as strings. Values are rounded to float32 first, then to half (as the C++
    writers do), so both paths give the same bits."""
    _require()
    rgb = np.asarray(rgb, dtype=np.float32)
    h, w, _ = rgb.shape
    names = ["R", "G", "B"]
    data = rgb
    if variance is not None:
        names += ["variance.R", "variance.G", "variance.B"]
        data = np.concatenate([rgb, np.asarray(variance, dtype=np.float32)], axis=2)
    spec = oiio.ImageSpec(w, h, len(names), "half" if half else "float")
    spec.channelnames = tuple(names)
    spec.attribute("compression", "zip")
    for k, v in (attributes or {}).items():
        spec.attribute(k, str(v))
    out = oiio.ImageOutput.create(str(path))
    if out is None or not out.open(str(path), spec):
        raise RuntimeError("cannot write %s: %s" % (path, oiio.geterror()))
    out.write_image(np.ascontiguousarray(data))
    out.close()


def srgb8(rgb, exposure=1.0):
    """Linear RGB -> sRGB-encoded uint8, clamped (as the renderer's PNG preview)."""
    x = np.nan_to_num(np.asarray(rgb, dtype=np.float64) * exposure, nan=0.0, posinf=1.0, neginf=0.0)
    x = np.clip(x, 0.0, 1.0)
    s = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1.0 / 2.4) - 0.055)
    return np.round(s * 255.0).astype(np.uint8)


def write_png(path, rgb8):
    """Writes an (H, W, 3) uint8 array as an 8-bit sRGB PNG, under a temporary name first so a
    reader never sees half a file."""
    _require()
    rgb8 = np.ascontiguousarray(rgb8, dtype=np.uint8)
    h, w, c = rgb8.shape
    path = str(path)
    tmp = "%s.tmp-%d.png" % (path, os.getpid())
    out = oiio.ImageOutput.create(tmp)
    spec = oiio.ImageSpec(w, h, c, "uint8")
    spec.attribute("oiio:ColorSpace", "sRGB")
    if out is None or not out.open(tmp, spec):
        raise RuntimeError("cannot write %s: %s" % (path, oiio.geterror()))
    ok = out.write_image(rgb8)
    out.close()
    if not ok:
        raise RuntimeError("cannot write %s: %s" % (path, out.geterror()))
    os.replace(tmp, path)


def read_png(path):
    """An 8-bit image as an (H, W, C) uint8 array (for tests of the writers)."""
    return _read_pixels(path, "uint8")[1].astype(np.uint8)


def box_downsample(image, factor):
    """Mean over factor x factor pixel boxes: POV-Ray rendered k times larger without AA
    becomes the same pixel box filter as the tracer's jittered samples."""
    if factor == 1:
        return image
    h, w, c = image.shape
    return image.reshape(h // factor, factor, w // factor, factor, c).mean(axis=(1, 3))
