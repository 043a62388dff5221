#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Checks that every source file of the repository carries this project's SPDX license line.

usage: spdx-check.py [--root DIR] [--fix] [--list] [-v]

A source file is one with a comment syntax this tool knows: C and C++ (.c .h .cpp .hpp .cc .inc,
`//`), linker scripts (.ld, `/* */`), CMake, Python, shell, scenario files, Makefiles and the
dot-files (`#`), and the CAN database (.dbc: the line opens the network comment, the one place a
DBC holds free text). Other files (Markdown, JSON, images, LICENSE) are not checked. The files are
the ones git knows, tracked or new and not ignored; outside a git checkout, every file under the
root except build/ and out/.

--fix adds the line where it is missing and changes nothing else: the shebang stays the first
line and a Python coding cookie the second; in a shell script the line goes after the opening
comment block, so that a `sed -n '2,Np' "$0"` usage printer prints what it printed before; a
file with another SPDX identifier is reported and left alone. Running --fix twice changes
nothing the second time.

Exit status: 0 every source file has the line (after --fix: has it now), 1 some file lacks it
or has another identifier, 2 bad usage.
"""
import argparse
import os
import re
import subprocess
import sys

LICENSE_ID = "Apache-2.0"
TAG = "SPDX-License-Identifier:"
# The tag counts only at the start of a comment (or of the DBC's network comment).
LINE_RE = re.compile(r'^\s*(?:#|//|/\*|\*|CM_ ")\s*SPDX-License-Identifier:\s*(\S+?)(?:\s*\*/)?\s*$')
# Only the head of a file is searched (the header comment); a DBC is searched whole, its network
# comment sits after the message definitions.
HEAD_LINES = 40

SLASH_EXT = {".c", ".h", ".cpp", ".hpp", ".cc", ".hh", ".cxx", ".inc"}
BLOCK_EXT = {".ld"}
HASH_EXT = {".cmake", ".py", ".sh", ".scn", ".mk", ".yml", ".yaml", ".toml", ".cfg"}
HASH_NAMES = {"CMakeLists.txt", "Makefile", ".clang-tidy", ".gitignore", ".clang-format",
              ".gitattributes"}
SKIP_DIRS = {".git", "build", "out"}


def kind_of(path, head):
    name = os.path.basename(path)
    ext = os.path.splitext(name)[1].lower()
    if ext in SLASH_EXT:
        return "slash"
    if ext in BLOCK_EXT:
        return "block"
    if ext == ".dbc":
        return "dbc"
    if name in HASH_NAMES or ext in HASH_EXT:
        return "hash"
    if head.startswith("#!"):
        return "hash"
    return None


def list_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], check=True, capture_output=True).stdout
        rels = sorted({p for p in out.decode().split("\0") if p})
        return [r for r in rels if os.path.isfile(os.path.join(root, r))]
    except (OSError, subprocess.CalledProcessError):
        rels = []
        for d, dirs, names in os.walk(root):
            dirs[:] = sorted(x for x in dirs if x not in SKIP_DIRS)
            rels += [os.path.relpath(os.path.join(d, n), root) for n in sorted(names)]
        return rels


def read_text(path):
    with open(path, "rb") as f:
        data = f.read()
    if b"\0" in data:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def found_ids(text, kind):
    lines = text.splitlines()
    if kind != "dbc":
        lines = lines[:HEAD_LINES]
    ids = []
    for line in lines:
        m = LINE_RE.search(line)
        if m:
            ids.append(m.group(1))
    return ids


def newline_of(text):
    return "\r\n" if "\r\n" in text else "\n"


def with_line(text, kind, path):
    """text with the SPDX line added, or None if this tool cannot place it safely."""
    nl = newline_of(text)
    lines = text.splitlines(keepends=True)
    if kind == "dbc":
        for i, line in enumerate(lines):
            if line.startswith('CM_ "'):
                lines[i] = f'CM_ "{TAG} {LICENSE_ID}{nl}' + line[len('CM_ "'):]
                return "".join(lines)
        return None  # no network comment to hold it
    comment = {"slash": f"// {TAG} {LICENSE_ID}", "block": f"/* {TAG} {LICENSE_ID} */",
               "hash": f"# {TAG} {LICENSE_ID}"}[kind]
    at = 0
    if lines and lines[0].startswith("#!"):
        at = 1
        if at < len(lines) and re.match(r"^[ \t\f]*#.*?coding[:=]", lines[at]):
            at = 2
        is_shell = re.search(r"\b(ba|da|k|z)?sh\b", lines[0]) is not None
        if is_shell or path.endswith(".sh"):
            while at < len(lines) and lines[at].startswith("#"):
                at += 1
    if lines and at == len(lines) and not lines[-1].endswith(("\n", "\r")):
        lines[-1] += nl
    lines.insert(at, comment + nl)
    return "".join(lines)


def main(argv):
    ap = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        epilog="exit status: 0 all carry the line, 1 some do not, 2 bad usage")
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."),
                    help="repository root (default: the checkout this script is in)")
    ap.add_argument("--fix", action="store_true", help="add the line where it is missing")
    ap.add_argument("--list", action="store_true", help="print every checked file and its kind")
    ap.add_argument("-v", "--verbose", action="store_true", help="also name the files not checked")
    a = ap.parse_args(argv)
    root = os.path.abspath(a.root)
    if not os.path.isdir(root):
        print(f"spdx-check: error: no folder {a.root}", file=sys.stderr)
        return 2

    missing, wrong, fixed, checked = [], [], [], 0
    for rel in list_files(root):
        path = os.path.join(root, rel)
        text = read_text(path)
        if text is None:
            if a.verbose:
                print(f"not checked (binary): {rel}")
            continue
        kind = kind_of(rel, text[:2])
        if kind is None:
            if a.verbose:
                print(f"not checked (no comment syntax known): {rel}")
            continue
        checked += 1
        if a.list:
            print(f"{kind:5} {rel}")
        ids = found_ids(text, kind)
        if ids:
            if any(i != LICENSE_ID for i in ids):
                wrong.append(f"{rel}: SPDX-License-Identifier {', '.join(ids)}, expected {LICENSE_ID}")
            continue
        if not a.fix:
            missing.append(rel)
            continue
        new = with_line(text, kind, rel)
        if new is None:
            missing.append(f"{rel} (no place to put the line; add it by hand)")
            continue
        mode = os.stat(path).st_mode
        with open(path, "w", encoding="utf-8", newline="") as f:
            f.write(new)
        os.chmod(path, mode)
        fixed.append(rel)

    for rel in fixed:
        print(f"spdx-check: added the line to {rel}")
    for rel in missing:
        print(f"spdx-check: no '{TAG} {LICENSE_ID}' line: {rel}")
    for msg in wrong:
        print(f"spdx-check: {msg}")
    if missing or wrong:
        hint = "" if a.fix else " (tools/spdx-check.py --fix adds the missing ones)"
        print(f"spdx-check: {len(missing) + len(wrong)} of {checked} source files fail{hint}")
        return 1
    print(f"spdx-check: {checked} source files carry {TAG} {LICENSE_ID}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
