#!/usr/bin/env python3
"""Checks that the documentation stands alone.

1. Every relative link of README.md and docs/*.md resolves to a file or folder of the source tree.
2. No file of the source tree refers to the team's internal notes, which users do not have.

Usage: check_docs.py SOURCE_DIR
"""
import os
import re
import subprocess
import sys

# Spelt in pieces so that this file does not match itself.
INTERNAL = ["../" + "shared", "CONTRACT" + ".md", "DESIGN" + ".md"]
# Section citations of those notes (the name, a space, a section number), which a user cannot follow.
CITATION = re.compile(rb"\b(?:" + b"CONTRACT" + rb"|" + b"DESIGN" + rb") \d")

LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE = re.compile(r"^\s*\[[^\]]+\]:\s*(\S+)", re.M)


def source_files(root):
    """The tracked files (git), or every file outside build folders when there is no git."""
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True, check=True).stdout
        return [p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for d, dirs, names in os.walk(root):
            dirs[:] = [x for x in dirs if x != ".git" and not x.startswith("build")]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
        return files


def links(text):
    text = re.sub(r"^(```|~~~).*?^\1", "", text, flags=re.M | re.S)  # fenced code
    text = re.sub(r"`[^`\n]*`", "", text)  # inline code
    return LINK.findall(text) + REFERENCE.findall(text)


def main():
    root = os.path.abspath(sys.argv[1])
    files = source_files(root)
    pages = ["README.md"] + sorted(f for f in files if re.fullmatch(r"docs/[^/]+\.md", f))
    problems, count = [], 0
    for page in pages:
        with open(os.path.join(root, page), encoding="utf-8") as f:
            text = f.read()
        for target in links(text):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith("#"):
                continue  # http:, mailto:, anchors within the page
            count += 1
            path = target.split("#", 1)[0]
            resolved = os.path.normpath(os.path.join(root, os.path.dirname(page), path))
            if not resolved.startswith(root + os.sep) and resolved != root:
                problems.append(f"{page}: link '{target}' leaves the source tree")
            elif not os.path.exists(resolved):
                problems.append(f"{page}: link '{target}' does not resolve")
    for name in files:
        path = os.path.join(root, name)
        if not os.path.isfile(path):
            continue
        with open(path, "rb") as f:
            data = f.read()
        for word in INTERNAL:
            if word.encode() in data:
                problems.append(f"{name}: mentions {word}, an internal reference users do not have")
        if CITATION.search(data):
            problems.append(f"{name}: cites a section of an internal reference users do not have")
    for p in problems:
        print(p)
    print(f"{len(pages)} pages, {count} relative links, {len(files)} files; {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
