#!/usr/bin/env python3
"""Fails when a C++ file of the repository differs from what clang-format makes of it.

Usage: check_format.py CLANG_FORMAT SOURCE_DIR. The files are those git tracks (or, outside
a git checkout, every .h/.cpp/.cxx under the source folders); build folders are skipped.
"""
import pathlib
import subprocess
import sys

FOLDERS = ["Core", "Filters", "Apps", "Testing", "Benchmarks", "Examples"]
SUFFIXES = {".h", ".hpp", ".cpp", ".cxx", ".hxx"}


def sources(root):
    try:
        out = subprocess.run(["git", "-C", str(root), "ls-files"], check=True,
                             capture_output=True, text=True).stdout.split()
        files = [root / f for f in out]
    except (OSError, subprocess.CalledProcessError):
        files = [p for d in FOLDERS for p in (root / d).rglob("*")]
    return sorted(f for f in files if f.suffix in SUFFIXES and f.is_file()
                  and f.relative_to(root).parts[0] in FOLDERS)


def main(clang_format, root):
    root = pathlib.Path(root)
    bad = []
    for f in sources(root):
        r = subprocess.run([clang_format, "--dry-run", "-Werror", str(f)],
                           capture_output=True, text=True)
        if r.returncode != 0:
            bad.append(str(f.relative_to(root)))
    for f in bad:
        print("not clang-formatted:", f)
    print(f"{len(bad)} of {len(sources(root))} files need clang-format -i")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
