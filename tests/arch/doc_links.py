#!/usr/bin/env python3
"""Every relative link to a Markdown page, from the docs and from the sources
whose doc strings become docs rows (docs/scenes.md comes from the settings
tables in engine headers), must name a page that exists and, with #anchor, a
heading or <a id="..."> on it. Pages get split and sections move (docs/solver.md
and docs/solver-studies.md): a link left behind would otherwise fail silently.

    python3 tests/arch/doc_links.py ROOT
"""
import os
import re
import sys

# [text](target) with a relative .md target, optionally #anchor, or a
# same-page (#anchor). Not http(s).
LINK = re.compile(r"\]\(([^)\s#]+\.md)?(#[^)\s]*)?\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
EXPLICIT = re.compile(r'<a\s+(?:id|name)="([^"]+)"')
# Sources whose strings carry docs links (C++ doc strings of the settings tables).
SOURCE_EXT = (".hpp", ".cpp", ".h")
SKIP_DIRS = {".git", "build", "node_modules"}
# The checker's own fixture, whose links are broken on purpose.
SKIP_PATHS = {os.path.join("tests", "data", "doc_links")}


def slug(heading):
    """GitHub's anchor of a heading: lower case, markup and punctuation
    dropped (hyphens and underscores kept), spaces to hyphens."""
    text = re.sub(r"`|\*\*|\*", "", heading)
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)  # a link keeps its text
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)  # \w is Unicode (letters such as σ stay; ×, a symbol, goes)
    return text.replace(" ", "-")


def anchors_of(path, cache={}):
    if path in cache:
        return cache[path]
    found = set()
    counts = {}
    in_code = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.lstrip().startswith("```"):
                in_code = not in_code
                continue
            if in_code:
                continue
            for a in EXPLICIT.findall(line):
                found.add(a)
            m = HEADING.match(line)
            if m:
                s = slug(m.group(2))
                n = counts.get(s, 0)
                counts[s] = n + 1
                found.add(s if n == 0 else f"{s}-{n}")
    cache[path] = found
    return found


def files_to_check(root):
    for dirpath, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")
                         and os.path.relpath(os.path.join(dirpath, d), root) not in SKIP_PATHS)
        for f in sorted(files):
            if f.endswith(".md") or f.endswith(SOURCE_EXT):
                yield os.path.join(dirpath, f)


def lines_of(path):
    """(line number, text) pairs. In a source, adjacent string literals
    ("...#the-" "rest") are joined first, so that a link split over two lines
    of a table is checked whole; its line is the one it starts on."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    if path.endswith(".md"):
        return list(enumerate(text.splitlines(), 1))
    out = []
    joined, start = "", 1
    for lineno, line in enumerate(text.splitlines(), 1):
        if not joined:
            start = lineno
        joined += line
        # A line ending in a string literal (and maybe a macro's backslash)
        # continues into the next line's literal.
        if re.search(r'"\s*\\?\s*$', line):
            continue
        out.append((start, re.sub(r'"\s*\\?\s*"', "", joined)))
        joined = ""
    if joined:
        out.append((start, joined))
    return out


def main(root):
    errors = []
    checked = 0
    for path in files_to_check(root):
        is_md = path.endswith(".md")
        # A source's doc-string links are relative to docs/ and a bare #anchor
        # names docs/scenes.md (the tables are rendered there); a page's are
        # relative to its own folder.
        for lineno, line in lines_of(path):
            for target, anchor in LINK.findall(line):
                if not target and not anchor:
                    continue
                if not target:
                    target = os.path.basename(path) if is_md else "scenes.md"
                base = os.path.dirname(path) if is_md else os.path.join(root, "docs")
                dest = os.path.normpath(os.path.join(base, target))
                rel = os.path.relpath(path, root)
                checked += 1
                if not os.path.isfile(dest):
                    errors.append(f"{rel}:{lineno}: {target}: no such page")
                    continue
                if anchor and anchor[1:] not in anchors_of(dest):
                    errors.append(f"{rel}:{lineno}: {target}{anchor}: no such heading or anchor")
    for e in errors:
        print(e)
    print(f"{checked} links checked, {len(errors)} broken")
    return 1 if errors else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: doc_links.py ROOT")
    sys.exit(main(sys.argv[1]))
