"""A minimal uncompressed scanline OpenEXR writer (float32 channels, string attributes), in
the standard library only, so that the fake renderer starts fast (OpenImageIO takes a second
to import). The runner reads its files with OpenImageIO, which checks the writer."""
import struct


def _attr(name, type_, data):
    return name.encode() + b"\0" + type_.encode() + b"\0" + struct.pack("<i", len(data)) + data


def write(path, width, height, channels, attributes=None):
    """channels: {name: flat list of width*height floats, row-major, top row first}."""
    names = sorted(channels)
    chlist = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for n in names) + b"\0"
    header = b"".join([
        struct.pack("<ii", 20000630, 2),
        _attr("channels", "chlist", chlist),
        _attr("compression", "compression", b"\0"),
        _attr("dataWindow", "box2i", struct.pack("<iiii", 0, 0, width - 1, height - 1)),
        _attr("displayWindow", "box2i", struct.pack("<iiii", 0, 0, width - 1, height - 1)),
        _attr("lineOrder", "lineOrder", b"\0"),
        _attr("pixelAspectRatio", "float", struct.pack("<f", 1.0)),
        _attr("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0)),
        _attr("screenWindowWidth", "float", struct.pack("<f", 1.0)),
    ] + [_attr(k, "string", str(v).encode()) for k, v in (attributes or {}).items()]) + b"\0"
    line_bytes = 4 * width * len(names)
    table_start = len(header)
    first = table_start + 8 * height
    offsets = b"".join(struct.pack("<Q", first + y * (8 + line_bytes)) for y in range(height))
    lines = []
    for y in range(height):
        data = b"".join(struct.pack("<%df" % width, *channels[n][y * width:(y + 1) * width]) for n in names)
        lines.append(struct.pack("<ii", y, len(data)) + data)
    with open(path, "wb") as f:
        f.write(header + offsets + b"".join(lines))
