#!/usr/bin/env python3
"""Checks that every "DESIGN §x" citation in the sources has a heading in Documentation/DESIGN.md.

A citation is "DESIGN §4.3", possibly continued by a list or a range of further sections:
"DESIGN §5, §6, §7", "DESIGN §4.1-§4.3", "DESIGN §8.6-8.7" (a range of sub-sections with the
same prefix is expanded: §4.1-§4.3 cites 4.1, 4.2 and 4.3). Words after a number end the
citation ("DESIGN §3 steps 2-6" cites §3 only).

A heading is a Markdown heading whose text starts with the section number:
"## 4. Segmentation", "### 4.3 Incompatibility", "#### 8.6.1 Fallback".

Searched: *.cpp *.h *.cxx *.py *.md under the repository root, except
Documentation/DESIGN.md itself, this script, hidden folders and build folders. References "§x" inside
DESIGN.md are checked against its own headings too.

    Utilities/check_design_refs.py [--root DIR] [--design FILE] [--quiet]

Prints every citation (file:line: §x) and the sections that have no heading; exits 1 when
one is missing, 2 when DESIGN.md cannot be read, 0 otherwise. Python 3, no dependencies.
"""
import argparse
import os
import re
import sys

EXTENSIONS = (".cpp", ".h", ".cxx", ".py", ".md")
NUMBER = r"\d+(?:\.\d+)*"
# "DESIGN §4.1" followed by any number of ", §x", " and §x", "-§x", "-x" continuations.
CITATION = re.compile(
    r"DESIGN\s*§\s*(" + NUMBER + r")((?:\s*(?:,|and|-|–)\s*§\s*" + NUMBER + r"|\s*[-–]\s*" + NUMBER + r")*)"
)
CONTINUATION = re.compile(r"\s*(,|and|-|–)\s*§?\s*(" + NUMBER + r")")
HEADING = re.compile(r"^#{1,6}\s+(" + NUMBER + r")\.?(?:\s|$)")
INTERNAL = re.compile(r"(?<!paper )§\s*(" + NUMBER + r")((?:\s*[-–]\s*§?\s*" + NUMBER + r")?)")


def expand_range(first, last):
    """§4.1-§4.3 -> 4.1, 4.2, 4.3 (same prefix, integer last parts); otherwise both ends."""
    a, b = first.split("."), last.split(".")
    if len(a) == len(b) and a[:-1] == b[:-1] and int(a[-1]) <= int(b[-1]):
        prefix = ".".join(a[:-1])
        return [(prefix + "." if prefix else "") + str(k) for k in range(int(a[-1]), int(b[-1]) + 1)]
    return [first, last]


def sections_of(match):
    """The section numbers one CITATION match names."""
    result = [match.group(1)]
    previous = match.group(1)
    for sep, number in CONTINUATION.findall(match.group(2)):
        if sep in ("-", "–"):
            result.extend(expand_range(previous, number)[1:])
        else:
            result.append(number)
        previous = number
    return result


def source_files(root, design):
    # The design document itself and this script (its examples are not citations).
    skip = {os.path.abspath(design), os.path.abspath(__file__)}
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and not d.startswith("build"))
        for name in sorted(files):
            path = os.path.join(folder, name)
            if name.endswith(EXTENSIONS) and os.path.abspath(path) not in skip:
                yield path


def citations(root, design):
    """(relative path, line number, section) for every citation, in file order."""
    found = []
    for path in source_files(root, design):
        try:
            with open(path, encoding="utf-8", errors="replace") as f:
                lines = f.read().split("\n")
        except OSError:
            continue
        for number, line in enumerate(lines, 1):
            for m in CITATION.finditer(line):
                for section in sections_of(m):
                    found.append((os.path.relpath(path, root), number, section))
    return found


def headings(text):
    return {m.group(1) for m in (HEADING.match(line) for line in text.split("\n")) if m}


def internal_references(text):
    """(line number, section) for every "§x" inside DESIGN.md outside code blocks (not
    "paper §x", a section of the paper); ranges
    "§4.1-§4.3" are expanded like citations."""
    refs, in_code = [], False
    for number, line in enumerate(text.split("\n"), 1):
        if line.lstrip().startswith("```"):
            in_code = not in_code
            continue
        if in_code or HEADING.match(line):
            continue
        for m in INTERNAL.finditer(line):
            first, rest = m.group(1), m.group(2)
            if rest:
                last = re.search(NUMBER, rest).group(0)
                refs.extend((number, s) for s in expand_range(first, last))
            else:
                refs.append((number, first))
    return refs


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.dirname(here), help="repository root")
    parser.add_argument("--design", help="the design document (default ROOT/Documentation/DESIGN.md)")
    parser.add_argument("--quiet", action="store_true", help="print only problems and the summary")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    design = os.path.abspath(args.design or os.path.join(root, "Documentation", "DESIGN.md"))
    try:
        with open(design, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        print("check_design_refs: cannot read %s: %s" % (design, e), file=sys.stderr)
        return 2
    have = headings(text)
    cited = citations(root, design)
    missing = [(p, n, s) for p, n, s in cited if s not in have]
    internal_missing = [(n, s) for n, s in internal_references(text) if s not in have]

    if not args.quiet:
        for path, number, section in cited:
            print("%s:%d: §%s%s" % (path, number, section, "" if section in have else "  MISSING"))
    for path, number, section in missing if args.quiet else []:
        print("%s:%d: §%s  MISSING" % (path, number, section))
    for number, section in internal_missing:
        print("%s:%d: §%s  MISSING (reference inside the design document)"
              % (os.path.relpath(design, root), number, section))
    distinct = sorted({s for _, _, s in cited}, key=lambda s: [int(x) for x in s.split(".")])
    print("%d citations in %d files, %d distinct sections; %d headings in %s; %s"
          % (len(cited), len({p for p, _, _ in cited}), len(distinct), len(have),
             os.path.relpath(design, root),
             "all resolve" if not missing and not internal_missing else
             "%d citation(s) and %d internal reference(s) without a heading"
             % (len(missing), len(internal_missing))))
    print("cited: " + " ".join("§" + s for s in distinct))
    return 1 if missing or internal_missing else 0


if __name__ == "__main__":
    sys.exit(main())
