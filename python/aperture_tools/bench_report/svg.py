"""Hand-written SVG for the bench report's charts (no plotting library): the drawing primitives,
a palette and markers safe for colour-blind readers, and linear or log axes with their ticks.
Coordinates are written with one decimal so the output is stable."""

import math
from xml.sax.saxutils import escape

from .formatting import fmt_si, fmt_sig


PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000",
           "#F0E442", "#999999"]
MARKERS = ["circle", "square", "triangle", "diamond"]
FONT = "font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\""


def _n(x):
    text = f"{x:.1f}"
    return "0.0" if text == "-0.0" else text


class Svg:
    def __init__(self, width, height):
        self.width, self.height = width, height
        self.parts = []

    def add(self, s):
        self.parts.append(s)

    def text(self, x, y, s, size=12, anchor="start", weight=None, rotate=None, color="#222"):
        extra = f' font-weight="{weight}"' if weight else ""
        if rotate is not None:
            extra += f' transform="rotate({rotate} {_n(x)} {_n(y)})"'
        self.add(f'<text x="{_n(x)}" y="{_n(y)}" font-size="{size}" text-anchor="{anchor}" '
                 f'fill="{color}"{extra}>{escape(s)}</text>')

    def line(self, x1, y1, x2, y2, color="#222", width=1, dash=None):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        self.add(f'<line x1="{_n(x1)}" y1="{_n(y1)}" x2="{_n(x2)}" y2="{_n(y2)}" '
                 f'stroke="{color}" stroke-width="{width}"{d}/>')

    def rect(self, x, y, w, h, fill, stroke=None):
        s = f' stroke="{stroke}"' if stroke else ""
        self.add(f'<rect x="{_n(x)}" y="{_n(y)}" width="{_n(w)}" height="{_n(h)}" fill="{fill}"{s}/>')

    def polyline(self, points, color, width=1.5, dash=None):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        pts = " ".join(f"{_n(x)},{_n(y)}" for x, y in points)
        self.add(f'<polyline points="{pts}" fill="none" stroke="{color}" stroke-width="{width}"{d}/>')

    def marker(self, x, y, shape, color, r=3.5, filled=True):
        fill = color if filled else "white"
        if shape == "circle":
            self.add(f'<circle cx="{_n(x)}" cy="{_n(y)}" r="{_n(r)}" fill="{fill}" stroke="{color}"/>')
        elif shape == "square":
            self.rect(x - r, y - r, 2 * r, 2 * r, fill, color)
        elif shape == "triangle":
            pts = f"{_n(x)},{_n(y - r * 1.2)} {_n(x - r * 1.1)},{_n(y + r * 0.8)} {_n(x + r * 1.1)},{_n(y + r * 0.8)}"
            self.add(f'<polygon points="{pts}" fill="{fill}" stroke="{color}"/>')
        else:
            pts = f"{_n(x)},{_n(y - r * 1.3)} {_n(x + r)},{_n(y)} {_n(x)},{_n(y + r * 1.3)} {_n(x - r)},{_n(y)}"
            self.add(f'<polygon points="{pts}" fill="{fill}" stroke="{color}"/>')

    def render(self):
        head = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width}" height="{self.height}" '
                f'viewBox="0 0 {self.width} {self.height}" {FONT}>')
        return "\n".join([head, f'<rect width="{self.width}" height="{self.height}" fill="white"/>']
                         + self.parts + ["</svg>"]) + "\n"


def _nice_step(span, target=5):
    raw = span / target
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        if raw <= m * mag:
            return m * mag
    return 10 * mag


class Axis:
    """Maps data to pixels; linear or log (base 10, or 2 for depth-like integer axes)."""

    def __init__(self, lo, hi, p0, p1, log=False, base=10, zero=False):
        self.log, self.base, self.p0, self.p1 = log, base, p0, p1
        if log:
            lo, hi = math.log(lo, base), math.log(hi, base)
            lo, hi = math.floor(lo + 1e-9), math.ceil(hi - 1e-9)
            if hi <= lo:
                hi = lo + 1
        else:
            if zero:
                lo = min(0.0, lo)
            if hi <= lo:
                hi = lo + 1.0
            step = _nice_step(hi - lo)
            lo = math.floor(lo / step + 1e-9) * step
            hi = math.ceil(hi / step - 1e-9) * step
            self.step = step
        self.lo, self.hi = lo, hi

    def __call__(self, v):
        t = (math.log(v, self.base) if self.log else v)
        return self.p0 + (t - self.lo) / (self.hi - self.lo) * (self.p1 - self.p0)

    def ticks(self):
        """[(value, label, major)]"""
        out = []
        if self.log:
            for e in range(int(self.lo), int(self.hi) + 1):
                v = float(self.base) ** e
                out.append((v, _tick_label(v), True))
                if self.base == 10 and self.hi - self.lo <= 4 and e < self.hi:
                    for m in (2, 5):
                        out.append((m * v, _tick_label(m * v), False))
        else:
            n = int(round((self.hi - self.lo) / self.step))
            for i in range(n + 1):
                v = self.lo + i * self.step
                out.append((v, _tick_label(v), True))
        return out


def _tick_label(v):
    if v == 0:
        return "0"
    if abs(v) >= 1000 or abs(v) < 0.01:
        if abs(v) >= 1000:
            number, _, prefix = fmt_si(v, 3).partition(" ")
            if "." in number:
                number = number.rstrip("0").rstrip(".")
            return number + prefix
        return f"{v:.0e}".replace("e-0", "e-")
    return fmt_sig(v, 3).rstrip("0").rstrip(".") if "." in fmt_sig(v, 3) else fmt_sig(v, 3)
