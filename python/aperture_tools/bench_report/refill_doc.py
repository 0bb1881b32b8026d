"""--doc for the bench report: replace the text between `<!-- BEGIN report:ID -->` and
`<!-- END report -->` by fragment ID, so the prose around generated tables survives
regeneration."""

import os
import re

from .build_report import render_fragment
from .formatting import InputError


BEGIN_RE = re.compile(r"<!-- BEGIN report:(\S+) -->\n")
END_MARK = "<!-- END report -->"


def update_doc(doc, out_dir, fragments):
    try:
        with open(doc, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise InputError(f"{doc}: cannot read: {e.strerror}") from None
    prefix = os.path.relpath(out_dir, os.path.dirname(os.path.abspath(doc)) or ".").replace(os.sep, "/") + "/"
    out, pos = [], 0
    count = 0
    for m in BEGIN_RE.finditer(text):
        if m.start() < pos:
            continue
        fid = m.group(1)
        end = text.find(END_MARK, m.end())
        if end < 0:
            line = text.count("\n", 0, m.start()) + 1
            raise InputError(f"{doc}:{line}: BEGIN report:{fid} without {END_MARK}")
        if fid not in fragments:
            line = text.count("\n", 0, m.start()) + 1
            raise InputError(f"{doc}:{line}: no fragment {fid} in these results "
                             f"(known: {', '.join(sorted(fragments))})")
        out.append(text[pos:m.end()])
        out.append(render_fragment(fragments[fid][2], prefix).rstrip("\n") + "\n")
        pos = end
        count += 1
    out.append(text[pos:])
    with open(doc, "w", encoding="utf-8", newline="\n") as f:
        f.write("".join(out))
    return count
