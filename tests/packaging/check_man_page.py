#!/usr/bin/env python3
"""Checks docs/singscope.1 against the program's --help, both ways.

Every verb of `singscope --help` has a `.SS` section; every option of `singscope VERB --help` is
a `.TP` item of that section or of COMMON OPTIONS; every `.TP` option item is an option of its
verb (or, under COMMON OPTIONS, of some verb or the program). Usage: check_man_page.py SINGSCOPE
MAN_PAGE
"""
import re
import subprocess
import sys


def help_text(exe, *args):
    return subprocess.run([exe, *args, "--help"], capture_output=True, text=True, check=True).stdout


def verbs_of(text):
    verbs, inside = [], False
    for line in text.splitlines():
        if line.startswith("Subcommands:"):
            inside = True
        elif inside and line.startswith("  ") and line.strip():
            verbs.append(line.split()[0])
        elif inside and line.strip() and not line.startswith(" "):
            inside = False
    return verbs


def options_of(text):
    """The option names (-o, --output, ...) of the Options: block of a --help text."""
    names, inside = set(), False
    for line in text.splitlines():
        if line.startswith("Options:"):
            inside = True
        elif inside and line.startswith("  -"):
            names.update(re.findall(r"--?[A-Za-z][\w-]*", line.split()[0]))
        elif inside and line.strip() and not line.startswith(" "):
            inside = False
    return names


def plain(roff):
    """A roff line without font escapes and with \\- as -."""
    line = re.sub(r"\\f[BIRP]", "", roff).replace("\\-", "-").replace("\\~", " ")
    if line.startswith("."):  # a macro such as .BI "--seed " S: drop the macro, keep the words
        line = line.split(None, 1)[1] if " " in line else ""
    return line.replace('"', " ")


def sections(page):
    """{(kind, title): [the option names of its .TP items]}, kind 'SH' or 'SS'."""
    out, current, lines = {}, None, page.splitlines()
    for i, line in enumerate(lines):
        if line.startswith((".SH", ".SS")):
            current = (line[1:3], line[4:].strip().strip('"'))
            out[current] = []
        elif line.startswith(".TP") and current and i + 1 < len(lines):
            item = plain(lines[i + 1])
            out[current].extend(re.findall(r"(?<![\w-])--?[A-Za-z][\w-]*", item))
    return out


def main():
    exe, man_path = sys.argv[1], sys.argv[2]
    with open(man_path, encoding="utf-8") as f:
        page = f.read()
    secs = sections(page)
    common = set(secs.get(("SH", "COMMON OPTIONS"), []))
    top = help_text(exe)
    verbs = verbs_of(top)
    problems = []
    if not verbs:
        problems.append("singscope --help lists no verbs")
    every_option = options_of(top)
    for verb in verbs:
        matches = [k for k in secs if k[0] == "SS" and k[1].split()[0] == verb]
        options = options_of(help_text(exe, verb))
        every_option |= options
        if not matches:
            problems.append(f"verb '{verb}' has no .SS section")
            continue
        items = set(secs[matches[0]])
        for o in sorted(options - items - common):
            problems.append(f"{verb}: option {o} of '{verb} --help' is not a .TP item of its section")
        for o in sorted(items - options):
            problems.append(f"{verb}: the man page lists {o}, which '{verb} --help' does not have")
    for o in sorted(common - every_option):
        problems.append(f"COMMON OPTIONS lists {o}, which no --help has")
    for k in secs:
        if k[0] == "SS" and k[1].split()[0] not in verbs:
            problems.append(f"section '{k[1]}' is not a verb of singscope --help")
    for p in problems:
        print(f"{man_path}: {p}")
    print(f"{len(verbs)} verbs, {len(every_option)} options checked; {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
