#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Checks tools/spdx-check.py --fix on a scratch tree: where it puts the line, that it keeps
shebangs, coding cookies, shell usage headers, file modes and line endings, that it leaves a
foreign identifier alone, and that a second --fix changes nothing.

usage: check_spdx_fix.py SPDX_CHECK_PY
"""
import os
import stat
import subprocess
import sys
import tempfile

LINE = "SPDX-License-Identifier: Apache-2.0"
FILES = {
    "a.cpp": "// Header comment.\nint f();\n",
    "run.sh": "#!/usr/bin/env bash\n# usage: run.sh X\n#   more usage\nset -e\necho hi\n",
    "tool.py": "#!/usr/bin/python3\n# -*- coding: utf-8 -*-\n\"\"\"Doc.\"\"\"\n",
    "plain.py": "\"\"\"Doc.\"\"\"\n",
    "CMakeLists.txt": "add_library(x INTERFACE)",
    "crlf.hpp": "#pragma once\r\nint g();\r\n",
    "map.ld": "/* memory */\nMEMORY {}\n",
    "case.scn": "name = x\n",
    "bus.dbc": 'VERSION ""\n\nCM_ "The bus.";\n',
    "other.c": "// SPDX-License-Identifier: MIT\nint h;\n",
    "notes.md": "# Notes\n",
}
WANT = {
    "a.cpp": "// " + LINE + "\n// Header comment.\nint f();\n",
    "run.sh": "#!/usr/bin/env bash\n# usage: run.sh X\n#   more usage\n# " + LINE + "\nset -e\necho hi\n",
    "tool.py": "#!/usr/bin/python3\n# -*- coding: utf-8 -*-\n# " + LINE + "\n\"\"\"Doc.\"\"\"\n",
    "plain.py": "# " + LINE + "\n\"\"\"Doc.\"\"\"\n",
    "CMakeLists.txt": "# " + LINE + "\nadd_library(x INTERFACE)",
    "crlf.hpp": "// " + LINE + "\r\n#pragma once\r\nint g();\r\n",
    "map.ld": "/* " + LINE + " */\n/* memory */\nMEMORY {}\n",
    "case.scn": "# " + LINE + "\nname = x\n",
    "bus.dbc": 'VERSION ""\n\nCM_ "' + LINE + '\nThe bus.";\n',
    "other.c": FILES["other.c"],
    "notes.md": FILES["notes.md"],
}


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    tool = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as d:
        for name, text in FILES.items():
            with open(os.path.join(d, name), "w", newline="") as f:
                f.write(text)
        os.chmod(os.path.join(d, "run.sh"), 0o755)
        first = subprocess.run([sys.executable, tool, "--root", d], capture_output=True, text=True)
        if first.returncode != 1:
            failures.append(f"check before --fix: exit {first.returncode}, expected 1")
        fix = subprocess.run([sys.executable, tool, "--root", d, "--fix"], capture_output=True, text=True)
        if fix.returncode != 1 or "other.c" not in fix.stdout:
            failures.append(f"--fix with a foreign identifier: exit {fix.returncode}, expected 1 naming other.c")
        for name, want in WANT.items():
            with open(os.path.join(d, name), newline="") as f:
                got = f.read()
            if got != want:
                failures.append(f"{name} after --fix: {got!r}, expected {want!r}")
        if not os.stat(os.path.join(d, "run.sh")).st_mode & stat.S_IXUSR:
            failures.append("run.sh lost its execute bit")
        snapshot = {n: open(os.path.join(d, n), newline="").read() for n in FILES}
        subprocess.run([sys.executable, tool, "--root", d, "--fix"], capture_output=True, text=True)
        for n in FILES:
            if open(os.path.join(d, n), newline="").read() != snapshot[n]:
                failures.append(f"{n}: a second --fix changed it")
        os.remove(os.path.join(d, "other.c"))
        last = subprocess.run([sys.executable, tool, "--root", d], capture_output=True, text=True)
        if last.returncode != 0:
            failures.append(f"check after --fix: exit {last.returncode}, expected 0: {last.stdout}")
    for f in failures:
        print("FAIL:", f)
    print(f"check_spdx_fix: {len(FILES)} files, {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
