#!/usr/bin/env python3
"""Compares two folders of JSON reports (make_reports.sh), ignoring run times: prints each report
that differs with the first differing keys, and the count. Exit 1 if any differs.

Usage: bench/reports/compare_reports.py BEFORE AFTER [--ignore KEY ...]
A key given with --ignore (e.g. a key a change adds on purpose) is dropped on both sides."""
import json
import os
import sys


def clean(value, ignored):
    if isinstance(value, dict):
        return {k: clean(v, ignored) for k, v in value.items()
                if "seconds" not in k and k != "timings" and k not in ignored}
    if isinstance(value, list):
        return [clean(v, ignored) for v in value]
    return value


def differences(a, b, path=""):
    if type(a) is not type(b):
        yield path
    elif isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                yield f"{path}/{k}"
            else:
                yield from differences(a[k], b[k], f"{path}/{k}")
    elif isinstance(a, list):
        if len(a) != len(b):
            yield f"{path} (length {len(a)} against {len(b)})"
        for i, (u, v) in enumerate(zip(a, b)):
            yield from differences(u, v, f"{path}[{i}]")
    elif a != b:
        yield path


def main():
    args = sys.argv[1:]
    ignored = {args[i + 1] for i, a in enumerate(args) if a == "--ignore" and i + 1 < len(args)}
    before, after = [a for i, a in enumerate(args) if a != "--ignore" and
                     (i == 0 or args[i - 1] != "--ignore")][:2]
    differing = 0
    for name in sorted(f for f in os.listdir(before) if f.endswith(".json")):
        a = clean(json.load(open(os.path.join(before, name))), ignored)
        try:
            b = clean(json.load(open(os.path.join(after, name))), ignored)
        except (OSError, ValueError) as e:
            print(f"{name}: missing or unreadable in {after} ({e.__class__.__name__})")
            differing += 1
            continue
        if a != b:
            differing += 1
            paths = list(differences(a, b))
            print(f"{name}: " + ", ".join(paths[:4]) + (" ..." if len(paths) > 4 else ""))
    print(f"compared, differing: {differing}")
    sys.exit(1 if differing else 0)


if __name__ == "__main__":
    main()
