"""Images for the POV-Ray reference runner, with numpy only (Debian's python3-numpy).

EXR files (the tracer's float32, POV-Ray's half) are read through `aperture-exr2pfm`, the
tracer's own OpenEXR reader, because python3-openimageio pulls in hundreds of libraries.
PNG output is a minimal encoder over zlib.
"""
import os
import struct
import subprocess
import tempfile
import zlib

import numpy as np


def read_pfm(path):
    """Little- or big-endian colour PFM -> float32 array (rows top-down, H x W x 3)."""
    with open(path, "rb") as f:
        if f.readline().strip() != b"PF":
            raise ValueError(path + ": not a colour PFM")
        width, height = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(width * height * 12), dtype="<f4" if scale < 0 else ">f4")
    return data.reshape(height, width, 3)[::-1].astype(np.float32)


def read_exr(path, exr2pfm, variance=False):
    """(radiance, variance-of-mean or None) of an EXR file."""
    with tempfile.TemporaryDirectory() as tmp:
        rgb, var = os.path.join(tmp, "rgb.pfm"), os.path.join(tmp, "var.pfm")
        subprocess.run([exr2pfm, path, rgb] + ([var] if variance else []), check=True)
        return read_pfm(rgb), (read_pfm(var) if variance else None)


def box_downsample(image, factor):
    """Mean over factor x factor pixel boxes: POV-Ray rendered k times larger without AA
    becomes the same pixel box filter as the tracer's jittered samples."""
    if factor == 1:
        return image
    h, w, c = image.shape
    return image.reshape(h // factor, factor, w // factor, factor, c).mean(axis=(1, 3))


def srgb8(linear):
    """The exact sRGB curve, clamped, rounded: what the tracer's WritePng writes."""
    x = np.clip(np.nan_to_num(linear, nan=0.0, posinf=0.0, neginf=0.0), 0.0, 1.0)
    s = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1.0 / 2.4) - 0.055)
    return np.round(s * 255.0).astype(np.uint8)


def write_png(path, rgb8):
    """8-bit RGB PNG (filter 0 on every row), written to a temporary name then renamed."""
    h, w, _ = rgb8.shape
    raw = b"".join(b"\x00" + rgb8[y].tobytes() for y in range(h))

    def chunk(kind, payload):
        body = kind + payload
        return struct.pack(">I", len(payload)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
           chunk(b"sRGB", b"\x00") + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    tmp = path + ".tmp-%d" % os.getpid()
    with open(tmp, "wb") as f:
        f.write(png)
    os.replace(tmp, path)
