#!/usr/bin/env python3
"""Lists the functions of C++ files longer than a limit (clang-formatted, Allman braces).

A function body is a line that is exactly "{" at the start of a line, closed by the next
"}" at the same column; the signature is the text before it. Usage:
  Utilities/function_lengths.py [--limit N] [--root DIR] [FILE...]
(exit 1 when one is longer; --root adds every .h/.cpp under DIR)
"""
import pathlib
import re
import sys


def functions(path):
    lines = open(path, encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        m = re.match(r"^(\s*)\{\s*$", lines[i])
        if m and i > 0:
            indent = m.group(1)
            sig = lines[i - 1].strip()
            j = i - 2
            while j >= 0 and not re.search(r"[;{}]\s*$", lines[j]) and lines[j].strip() and not lines[j].strip().startswith("//"):
                sig = lines[j].strip() + " " + sig
                j -= 1
            is_function = "(" in sig and not re.match(r"^(namespace|struct|class|enum|union|extern)\b", sig) \
                and not re.match(r"^(if|for|while|switch|else|do|try|catch)\b", sig) and "=" not in sig.split("(")[0]
            k = i + 1
            while k < len(lines) and not re.match("^" + re.escape(indent) + r"\}", lines[k]):
                k += 1
            if is_function and len(indent) <= 2:
                name = re.sub(r"\s*\(.*", "", sig).split()[-1] if sig.split("(")[0].split() else sig
                yield name, i + 1, k - i + 1
                i = k
        i += 1


def main(argv):
    limit = 150
    if argv[:1] == ["--limit"]:
        limit = int(argv[1])
        argv = argv[2:]
    if argv[:1] == ["--root"]:
        root = pathlib.Path(argv[1])
        argv = argv[2:] + sorted(str(p) for p in root.rglob("*") if p.suffix in (".h", ".cpp"))
    long_ones = []
    for path in argv:
        for name, line, n in functions(path):
            if n > limit:
                long_ones.append((n, path, line, name))
    for n, path, line, name in sorted(long_ones, reverse=True):
        print(f"{n:5d}  {path}:{line}  {name}")
    print(f"{len(long_ones)} functions longer than {limit} lines")
    return 1 if long_ones else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
