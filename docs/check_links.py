#!/usr/bin/env python3
"""Check every relative link in README.md, bench/NOTES.md and docs/**/*.md.

A link must name a file or folder that exists, relative to the page that holds it. A link with
an anchor into a Markdown page must name one of that page's headings, as mkdocs (Python-Markdown's
toc: lower case, punctuation dropped, runs of spaces and '-' to one '-', repeats get _1, _2) or
GitHub (punctuation dropped, each space to '-', repeats get -1, -2) would spell it.
Links inside fenced code blocks and code spans are not links and are skipped.

With --run BUILD_DIR it instead runs the commands shown on the pages that are marked for it: a
fenced block opened by ```console right after a line `<!-- run -->`; each of its lines that
starts with `$ ` is run by bash in REPO_ROOT, with BUILD_DIR/tracer/cli (the `aperture` binary)
first on PATH, and must exit 0 within TIMEOUT seconds (20). Lines without `$ ` are the output
shown to the reader and are not compared.

Usage: check_links.py [--run BUILD_DIR] [REPO_ROOT]    (default: the folder above this one)
Exit status: 0 when every link resolves (or every marked command succeeds), 1 otherwise; each
failure is printed as FILE:LINE. Standard library only.
"""
import os
import subprocess
import pathlib
import re
import sys
import unicodedata

LINK = re.compile(r'!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)')
HTML_LINK = re.compile(r'<(?:a|img)\s[^>]*?(?:href|src)="([^"]+)"', re.I)
HEADING = re.compile(r'^(#{1,6})\s+(.*?)\s*#*\s*$')
FENCE = re.compile(r'^\s*(```|~~~)')
CODE_SPAN = re.compile(r'(`+)(?:(?!\1).)+?\1')


def strip_inline(text):
    """Heading text as rendered: links to their text, emphasis and code marks dropped."""
    text = re.sub(r'!?\[([^\]]*)\]\([^)]*\)', r'\1', text)
    text = re.sub(r'<[^>]+>', '', text)
    return text.replace('`', '').replace('*', '').replace('\\', '')


def slug_mkdocs(text):
    text = unicodedata.normalize('NFKD', text).encode('ascii', 'ignore').decode('ascii')
    text = re.sub(r'[^\w\s-]', '', text).strip().lower()
    return re.sub(r'[-\s]+', '-', text)


def slug_github(text):
    text = text.strip().lower()
    text = re.sub(r'[^\w\- ]', '', text)
    return text.replace(' ', '-')


def lines_outside_fences(path):
    """(line number, text) of every line not inside a fenced code block."""
    inside = None
    for number, line in enumerate(path.read_text(encoding='utf-8').split('\n'), 1):
        fence = FENCE.match(line)
        if fence:
            if inside is None:
                inside = fence.group(1)
            elif inside == fence.group(1):
                inside = None
            continue
        if inside is None:
            yield number, line


_anchors = {}


def anchors(path):
    if path not in _anchors:
        found = set()
        seen_mk, seen_gh = {}, {}
        for _, line in lines_outside_fences(path):
            heading = HEADING.match(line)
            if not heading:
                continue
            text = strip_inline(heading.group(2))
            for slug, seen, sep in ((slug_mkdocs(text), seen_mk, '_'), (slug_github(text), seen_gh, '-')):
                count = seen.get(slug, 0)
                seen[slug] = count + 1
                found.add(slug if count == 0 else '%s%s%d' % (slug, sep, count))
        # explicit anchors: <a id="x"> / <a name="x">, and attr_list's {#x}
        text = path.read_text(encoding='utf-8')
        found.update(re.findall(r'<a\s+(?:id|name)="([^"]+)"', text))
        found.update(re.findall(r'\{#([\w-]+)\}', text))
        _anchors[path] = found
    return _anchors[path]


def links(path):
    for number, line in lines_outside_fences(path):
        line = CODE_SPAN.sub('', line)
        for match in LINK.finditer(line):
            yield number, match.group(1)
        for match in HTML_LINK.finditer(line):
            yield number, match.group(1)


def check(root):
    pages = [root / 'README.md', root / 'bench' / 'NOTES.md'] + sorted((root / 'docs').rglob('*.md'))
    errors = 0
    count = 0
    for page in pages:
        if not page.exists():
            continue
        for number, url in links(page):
            if re.match(r'^[a-zA-Z][a-zA-Z0-9+.-]*:', url) or url.startswith('//'):
                continue  # http:, https:, mailto: ...
            count += 1
            target, _, anchor = url.partition('#')
            where = '%s:%d' % (page.relative_to(root), number)
            if target.startswith('/'):
                print('%s: absolute link %s (write it relative to the page)' % (where, url))
                errors += 1
                continue
            resolved = (page.parent / target).resolve() if target else page
            if not resolved.exists():
                print('%s: %s: no such file' % (where, url))
                errors += 1
                continue
            if anchor and resolved.is_file() and resolved.suffix == '.md':
                if anchor not in anchors(resolved):
                    print('%s: %s: no heading with anchor #%s in %s'
                          % (where, url, anchor, resolved.relative_to(root)))
                    errors += 1
    print('%d relative links in %d pages checked, %d broken' % (count, len(pages), errors))
    return errors


TIMEOUT = 20


def marked_commands(path):
    """(line number, command) of every `$ ` line in a ```console block marked <!-- run -->."""
    lines = path.read_text(encoding='utf-8').split('\n')
    for i, line in enumerate(lines):
        if line.strip() != '<!-- run -->':
            continue
        if i + 1 >= len(lines) or not lines[i + 1].strip().startswith('```console'):
            yield i + 1, None  # a marker with no console block after it
            continue
        for j in range(i + 2, len(lines)):
            if lines[j].strip().startswith('```'):
                break
            if lines[j].startswith('$ '):
                yield j + 1, lines[j][2:]


def run_commands(root, build):
    pages = [root / 'README.md'] + sorted((root / 'docs').rglob('*.md'))
    binary_dir = build / 'tracer' / 'cli'
    if not (binary_dir / 'aperture').exists():
        print('%s: no aperture binary here; build first (cmake --build %s)' % (binary_dir, build))
        return 1
    env = dict(os.environ, PATH='%s%s%s' % (binary_dir, os.pathsep, os.environ.get('PATH', '')))
    errors = count = 0
    for page in pages:
        for number, command in marked_commands(page):
            where = '%s:%d' % (page.relative_to(root), number)
            if command is None:
                print('%s: <!-- run --> not followed by a ```console block' % where)
                errors += 1
                continue
            count += 1
            try:
                done = subprocess.run(['bash', '-c', command], cwd=root, env=env, timeout=TIMEOUT,
                                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            except subprocess.TimeoutExpired:
                print('%s: `%s` ran past %d s' % (where, command, TIMEOUT))
                errors += 1
                continue
            if done.returncode != 0:
                print('%s: `%s` exited %d:\n%s' % (where, command, done.returncode, done.stdout[-2000:]))
                errors += 1
    print('%d marked commands run, %d failed' % (count, errors))
    return errors


def main():
    args = sys.argv[1:]
    build = None
    if args[:1] == ['--run']:
        if len(args) < 2:
            sys.exit('usage: check_links.py [--run BUILD_DIR] [REPO_ROOT]')
        build = pathlib.Path(args[1]).resolve()
        args = args[2:]
    root = pathlib.Path(args[0] if args else pathlib.Path(__file__).resolve().parent.parent).resolve()
    if build is not None:
        sys.exit(1 if run_commands(root, build) else 0)
    sys.exit(1 if check(root) else 0)


if __name__ == '__main__':
    main()
