#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Mutation campaign: does the fast test suite notice a plausible bug?

  tools/mutate.py [--jobs N] [--only ID,...] [--filter FILE] [--first ID,...] [--timeout S]
                  [--work DIR] [--report DIR] [--min-kill-rate PCT] [--targets T,...]
                  [--tests REGEX] [--check | --list]

The catalogue is tools/mutants/*.tsv: one mutant a line, tab-separated columns
  id  file  occurrence  expect  pattern  replacement  why
`pattern` is a literal string (not a regex) and `occurrence` says which of its occurrences in
`file` (1-based) is replaced; `\\t`, `\\n` and `\\\\` are escapes in pattern and replacement.
`expect` is `kill` (a bug the tests must catch) or `equivalent` (the program is the same; `why`
gives the reason). Lines starting with '#' and blank lines are comments.
tools/mutants/modules.tsv lists the modules the catalogue must cover (a glob per line, or a
file with the reason why it holds nothing to mutate).

How a run works: each worker copies the source tree once into WORK/worker-N/tree (the files git
knows, tracked or untracked, without build/), configures WORK/worker-N/tree/build/host with the
host preset and ccache, builds it and runs the fast suite unmutated (the baseline must pass).
Then per mutant: replace the occurrence and look for the first failing fast test (`ctest -LE
"hil|target|lint|mutation|fuzz|sanitize|package"`) in two stages. Stage 1 builds, one at a time,
the test programs that depend on the mutated file (through their own objects or the static
libraries they link), the ones that killed earlier mutants of the file first, then those whose
own sources include the file or its header, then the cheapest to rebuild, and runs each one's
tests as soon as it is built: the first failure kills the mutant, and the rest of the tree is
not rebuilt. Stage 2, only for a mutant stage 1 did not kill, rebuilds everything and runs the
fast tests whose programs that rebuild changed and that stage 1 did not run already.
Then the file is put back. A test whose programs did not change runs exactly the
baseline's code and cannot notice the mutant; a test that names no program of the build tree
(a script reading only sources, e.g. busload.py) runs in the baseline only. A worker takes the
mutants of one file in a row, so the restoring rebuild is skipped (the next mutant of the same
file is applied before the build) and only a change of file costs a (ccache-hit) rebuild. Files
cheap to rebuild go first (--first puts chosen mutants ahead), and the report is rewritten after
every mutant, so a run cut short still leaves its table. The work directories are kept, so a
second run is incremental.

Outcomes: killed (by which tests; a timeout counts as killed), survived, equivalent (an
`equivalent` mutant that survived, as it must), did not build, pattern not found (the code
changed: refresh the catalogue). Kill rate = killed / (killed + survived) over the mutants
expected to be killed that built.

Exit status: 0 when every mutant's pattern was found, no `equivalent` mutant was killed and the
kill rate is at least --min-kill-rate; 1 otherwise (or when the baseline fails); 2 bad usage.
Progress goes to stderr; the table to REPORT/mutation.md and REPORT/mutation.json.
"""
import argparse
import fnmatch
import hashlib
import json
import os
import queue
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CATALOGUE_DIR = ROOT / "tools" / "mutants"
MODULES_FILE = CATALOGUE_DIR / "modules.tsv"
COLUMNS = ["id", "file", "occurrence", "expect", "pattern", "replacement", "why"]
EXPECTS = ("kill", "equivalent")
# The fast suite: every host test but those that need a VM or QEMU, the linters and this
# campaign itself (its label regex also matches the smoke subset's mutation_smoke).
FAST_EXCLUDE = "hil|target|lint|mutation|fuzz|sanitize|package"

KILLED, SURVIVED, EQUIVALENT = "killed", "survived", "equivalent"
NO_BUILD, NOT_FOUND = "did not build", "pattern not found"
NOT_RUN = "not run yet"  # only in the report written while a run is in progress


class UsageError(Exception):
    pass


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def unescape(s):
    out, i = [], 0
    while i < len(s):
        c = s[i]
        if c == "\\" and i + 1 < len(s):
            nxt = s[i + 1]
            out.append({"t": "\t", "n": "\n", "\\": "\\"}.get(nxt, "\\" + nxt))
            i += 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def load_catalogue(directory):
    """Every mutant of directory/*.tsv (except modules.tsv), in file order."""
    mutants, seen = [], {}
    files = sorted(p for p in directory.glob("*.tsv") if p.name != MODULES_FILE.name)
    if not files:
        raise UsageError(f"no catalogue files in {directory}")
    for path in files:
        for lineno, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if not raw.strip() or raw.startswith("#"):
                continue
            where = f"{path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}:{lineno}"
            cols = raw.split("\t")
            if cols[0] == "id":
                continue  # header
            if len(cols) != len(COLUMNS):
                raise UsageError(f"{where}: {len(cols)} columns, expected {len(COLUMNS)} "
                                 f"({', '.join(COLUMNS)})")
            m = dict(zip(COLUMNS, cols))
            if m["id"] in seen:
                raise UsageError(f"{where}: duplicate id {m['id']} (first at {seen[m['id']]})")
            seen[m["id"]] = where
            if not m["occurrence"].isdigit() or int(m["occurrence"]) < 1:
                raise UsageError(f"{where}: occurrence must be a whole number >= 1")
            if m["expect"] not in EXPECTS:
                raise UsageError(f"{where}: expect must be one of {', '.join(EXPECTS)}")
            if not m["why"].strip():
                raise UsageError(f"{where}: the why column is empty")
            m["occurrence"] = int(m["occurrence"])
            m["pattern"] = unescape(m["pattern"])
            m["replacement"] = unescape(m["replacement"])
            if not m["pattern"] or m["pattern"] == m["replacement"]:
                raise UsageError(f"{where}: empty pattern or replacement equal to the pattern")
            m["where"] = where
            mutants.append(m)
    return mutants


def load_modules(path):
    """(glob, reason-or-None) per line of modules.tsv."""
    out = []
    for raw in path.read_text(encoding="utf-8").splitlines():
        if not raw.strip() or raw.startswith("#"):
            continue
        cols = raw.split("\t")
        out.append((cols[0], cols[1] if len(cols) > 1 and cols[1].strip() else None))
    return out


def apply_mutant(text, m):
    """The mutated text, or None if the occurrence is not there."""
    pos = -1
    for _ in range(m["occurrence"]):
        pos = text.find(m["pattern"], pos + 1)
        if pos < 0:
            return None
    return text[:pos] + m["replacement"] + text[pos + len(m["pattern"]):]


def source_files(src):
    """Relative paths of the tree's files: what git knows (tracked or untracked, not ignored)."""
    try:
        out = subprocess.run(["git", "-C", str(src), "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], check=True, capture_output=True).stdout
        files = [f for f in out.decode().split("\0") if f]
        return [f for f in files if (src / f).is_file()]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for dirpath, dirnames, filenames in os.walk(src):
            rel = Path(dirpath).relative_to(src)
            dirnames[:] = [d for d in dirnames if not (rel == Path(".") and d in ("build", "out", ".git"))]
            files += [str(rel / f) for f in filenames]
        return files


def sync_tree(src, dst):
    """Mirror src's files into dst: copy what differs in content (with a fresh mtime, so that
    make rebuilds what depends on it), delete what src no longer has (build/ is left alone).
    Returns the number of files copied."""
    want = set(source_files(src))
    copied = 0
    for rel in want:
        s, d = src / rel, dst / rel
        try:
            if d.stat().st_size == s.stat().st_size and d.read_bytes() == s.read_bytes():
                continue
        except FileNotFoundError:
            pass
        d.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(s, d)
        shutil.copymode(s, d)
        copied += 1
    for dirpath, dirnames, filenames in os.walk(dst):
        rel = Path(dirpath).relative_to(dst)
        if rel == Path("."):
            dirnames[:] = [x for x in dirnames if x != "build"]
        for f in filenames:
            if str(rel / f) not in want:
                (Path(dirpath) / f).unlink()
    return copied


def run(cmd, cwd, timeout_s, env=None):
    """(returncode or None on timeout, combined output). The child gets its own process group,
    which is killed on timeout."""
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout_s)
        return p.returncode, out.decode(errors="replace")
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, _ = p.communicate()
        return None, out.decode(errors="replace")


class Worker:
    def __init__(self, index, args, build_jobs):
        self.index = index
        self.args = args
        self.base = Path(args.work) / f"worker-{index}"
        self.tree = self.base / "tree"
        self.build = self.tree / "build" / "host"
        self.dirty = self.base / "mutated-file"  # names the file a mutant is applied to
        self.build_jobs = build_jobs
        self.env = dict(os.environ, CMAKE_CXX_COMPILER_LAUNCHER="ccache",
                        CMAKE_C_COMPILER_LAUNCHER="ccache", CTEST_OUTPUT_ON_FAILURE="0")

    def prepare(self):
        """Copy, configure, build and run the baseline. Returns an error text or None."""
        self.tree.mkdir(parents=True, exist_ok=True)
        n = sync_tree(ROOT, self.tree)
        # A run interrupted during a mutant left objects built from it: the file is restored
        # above (or was), so make it newer than those objects.
        if self.dirty.exists():
            stale = self.tree / self.dirty.read_text().strip()
            if stale.is_file():
                os.utime(stale)
            self.dirty.unlink()
        log(f"worker {self.index}: tree {self.tree} ({n} files copied)")
        if not (self.build / "CMakeCache.txt").exists():
            rc, out = run(["cmake", "--preset", "host"], self.tree, self.args.build_timeout, self.env)
            if rc != 0:
                return f"configure failed:\n{out[-3000:]}"
        rc, out = self.build_tree()
        if rc != 0:
            return f"baseline build failed:\n{out[-3000:]}"
        self.tests = self.list_tests()
        if not self.tests:
            return "no fast tests found (ctest --show-only failed or listed none)"
        self.map_targets()
        t0 = time.monotonic()
        failed, out = self.run_suite(self.args.build_timeout, sorted(self.tests))
        self.baseline_s = time.monotonic() - t0
        if failed:
            return f"baseline suite failed ({', '.join(failed)}):\n{out[-3000:]}"
        log(f"worker {self.index}: baseline passed in {self.baseline_s:.1f} s")
        return None

    def list_tests(self):
        """{name: [file or directory arguments inside the build tree]} of the fast suite."""
        cmd = ["ctest", "--test-dir", str(self.build), "-LE", FAST_EXCLUDE, "--show-only=json-v1"]
        if self.args.tests:
            cmd += ["-R", self.args.tests]
        rc, out = run(cmd, self.tree, 300, self.env)
        if rc != 0:
            return None
        tests = {}
        build = str(self.build)
        for t in json.loads(out[out.index("{"):])["tests"]:
            args = [a for a in t.get("command", []) if a.startswith(build)]
            tests[t["name"]] = args
        return tests

    def map_targets(self):
        """What stage 1 needs: the objects of every target (their dependency files), the static
        libraries each target links, and the tests that run exactly one program of the tree
        (a target of the same name)."""
        self.objects = {}  # target -> [dependency file of each of its objects]
        self.links = {}    # target -> [library targets it links]
        for d in self.build.rglob("CMakeFiles/*.dir"):
            t = d.name[:-len(".dir")]
            self.objects[t] = list(d.rglob("*.o.d"))
            link = d / "link.txt"
            libs = []
            if link.is_file():
                for word in link.read_text(errors="replace").split():
                    name = Path(word).name
                    if word.endswith(".a") and name.startswith("lib") and not word.startswith("/usr"):
                        libs.append(name[3:-2])
            self.links[t] = libs
        self.unit_tests = {}  # target -> [test names]
        for name, args in self.tests.items():
            progs = [Path(a).name for a in args if Path(a).is_file() and os.access(a, os.X_OK)]
            if len(progs) == 1 and len(args) == 1 and progs[0] in self.objects:
                self.unit_tests.setdefault(progs[0], []).append(name)
        self.dep_cache = {}

    def dependents(self, rel):
        """{test program target: (objects of it, own or in a linked library, that include rel;
        whether its own objects include rel or rel's header, i.e. it tests that module)}."""
        if rel in self.dep_cache:
            return self.dep_cache[rel]
        tail = "/" + rel
        header = "/" + Path(rel).stem + ".hpp"
        own, direct = {}, {}
        for t, deps in self.objects.items():
            n, d = 0, False
            for dep in deps:
                try:
                    text = dep.read_text(errors="replace")
                except OSError:
                    continue
                n += tail in text
                d = d or tail in text or header in text
            own[t], direct[t] = n, d
        out = {}
        for t in self.unit_tests:
            n = own.get(t, 0) + sum(own.get(lib, 0) for lib in self.links.get(t, []))
            if n:
                out[t] = (n, direct.get(t, False))
        self.dep_cache[rel] = out
        return out

    def stamps(self):
        """mtime of every build-tree file the fast tests name, and of the newest file under
        each directory they name (a directory stands for the programs in it)."""
        out = {}
        for args in self.tests.values():
            for a in args:
                if a in out:
                    continue
                p = Path(a)
                try:
                    out[a] = p.stat().st_mtime_ns if p.is_file() else max(
                        (q.stat().st_mtime_ns for q in p.rglob("*") if q.is_file() and os.access(q, os.X_OK)),
                        default=0)
                except OSError:
                    out[a] = 0
        return out

    def affected(self, before):
        """The fast tests whose executables (or program directories) the last build changed.
        make rebuilds exactly what depends on the mutated file, so a test none of whose programs
        changed runs the same code as the baseline and cannot notice the mutant."""
        after = self.stamps()
        changed = {a for a in after if after[a] != before.get(a)}
        return sorted(n for n, args in self.tests.items() if any(a in changed for a in args))

    def build_tree(self, targets=None):
        cmd = ["cmake", "--build", str(self.build), "-j", str(self.build_jobs)]
        for t in (targets if targets is not None else self.args.targets):
            cmd += ["--target", t]
        return run(cmd, self.tree, self.args.build_timeout, self.env)

    def run_suite(self, timeout_s, names, stop_on_failure=False):
        """Names of the failed tests among names ([] if all passed; ['timeout'] if the suite
        hung). stop_on_failure: ctest stops after the first failure (enough to kill a mutant)."""
        if not names:
            return [], ""
        failed_log = self.build / "Testing" / "Temporary" / "LastTestsFailed.log"
        if failed_log.exists():
            failed_log.unlink()
        regex = "^(" + "|".join(re.escape(n) for n in names) + ")$"
        cmd = ["ctest", "--test-dir", str(self.build), "-LE", FAST_EXCLUDE, "-R", regex,
               "--timeout", str(int(timeout_s)), "--no-tests=error", "-j", str(self.build_jobs)]
        if stop_on_failure:
            cmd.append("--stop-on-failure")
        rc, out = run(cmd, self.tree, timeout_s + 30, self.env)
        if rc is None:
            return ["timeout"], out
        if rc == 0:
            return [], out
        names = []
        if failed_log.exists():
            for line in failed_log.read_text().splitlines():
                names.append(line.split(":", 1)[-1])
        for line in out.splitlines():  # ctest marks the hung ones "(Timeout)"
            if "(Timeout)" in line:
                name = line.split("-", 1)[-1].split("(")[0].strip()
                names = [f"{x} (timeout)" if x == name else x for x in names]
        return names or ["ctest"], out

    def mutate(self, m, pending_restore):
        """Run one mutant. pending_restore: (path, text) of the last mutant's file, restored
        here before this one is applied."""
        target = self.tree / m["file"]
        if pending_restore and pending_restore[0] != target:
            pending_restore[0].write_text(pending_restore[1], encoding="utf-8")
            pending_restore = None  # the build below rebuilds its objects too
        original = pending_restore[1] if pending_restore else target.read_text(encoding="utf-8")
        mutated = apply_mutant(original, m)
        if mutated is None:
            return {"outcome": NOT_FOUND}, (target, original) if pending_restore else None
        self.dirty.write_text(m["file"])
        target.write_text(mutated, encoding="utf-8")
        before = self.stamps()
        res = {"build_s": 0.0, "test_s": 0.0, "tests_run": 0}

        def no_build(out):
            first_error = next((ln for ln in out.splitlines() if "error" in ln), out[-300:])
            res.update(outcome=NO_BUILD, detail=first_error.strip()[:300])
            return res, (target, original)

        def timed(key, fn, *a, **kw):
            t0 = time.monotonic()
            r = fn(*a, **kw)
            res[key] = round(res[key] + time.monotonic() - t0, 1)
            return r

        res["file_sha1"] = hashlib.sha1(original.encode()).hexdigest()
        ran = set()
        if not self.args.targets:  # the smoke subset names its targets: no stage 1 there
            for prog in self.stage1_order(m["file"]):
                rc, out = timed("build_s", self.build_tree, [prog])
                if rc != 0:
                    return no_build(out)
                names = self.unit_tests[prog]
                ran.update(names)
                res["tests_run"] += len(names)
                failed, _ = timed("test_s", self.run_suite, self.args.timeout, names, True)
                if failed:
                    self.learn(m["file"], failed)
                    res.update(outcome=KILLED, killed_by=failed, stage=1)
                    return res, (target, original)
        rc, out = timed("build_s", self.build_tree)
        if rc != 0:
            return no_build(out)
        names = [n for n in self.affected(before) if n not in ran]
        res["tests_run"] += len(names)
        failed, _ = timed("test_s", self.run_suite, self.args.timeout, names, True)
        if failed:
            res.update(outcome=KILLED, killed_by=failed, stage=2)
        else:
            res["outcome"] = EQUIVALENT if m["expect"] == "equivalent" else SURVIVED
        return res, (target, original)

    def stage1_order(self, rel):
        """The test programs depending on rel: the ones that killed mutants of rel before first
        (most kills first), then those that test rel's module directly (their own sources
        include it or its header), then the fewest objects to rebuild."""
        deps = self.dependents(rel)
        kills = self.killers.get(rel, {})
        score = {t: sum(kills.get(n, 0) for n in self.unit_tests[t]) for t in deps}
        return sorted(deps, key=lambda t: (-score[t], not deps[t][1], deps[t][0], t))

    def learn(self, rel, failed):
        with self.killers_lock:
            per = self.killers.setdefault(rel, {})
            for name in failed:
                per[name.split(" ")[0]] = per.get(name.split(" ")[0], 0) + 1

    def finish(self, pending_restore):
        """Puts the last mutated file back. Its objects are still the mutant's: the next run
        rebuilds them (the dirty marker stays for that)."""
        if pending_restore:
            pending_restore[0].write_text(pending_restore[1], encoding="utf-8")


def coverage(mutants, modules):
    """(module file -> mutant count, problems) over modules.tsv: every file a glob matches is a
    module; a line with a reason exempts the files it matches (a specific line may exempt some
    files of a broader glob)."""
    files = source_files(ROOT)
    reasons, problems = {}, []
    for glob, reason in modules:
        matched = [f for f in files if fnmatch.fnmatch(f, glob)]
        if not matched:
            problems.append(f"modules.tsv: '{glob}' matches no file")
        for f in matched:
            if reason is not None or f not in reasons:
                reasons[f] = reason if reason is not None else reasons.get(f)
    counts = {}
    for f, reason in sorted(reasons.items()):
        n = sum(1 for m in mutants if m["file"] == f)
        counts[f] = n
        if n == 0 and reason is None:
            problems.append(f"{f}: no mutant in the catalogue and no reason in modules.tsv")
        if n > 0 and reason is not None:
            problems.append(f"{f}: has mutants but modules.tsv says: {reason}")
    return counts, problems


def check_patterns(mutants):
    """Outcome NOT_FOUND per mutant whose occurrence is not in the source tree."""
    bad = {}
    for m in mutants:
        path = ROOT / m["file"]
        if not path.is_file() or apply_mutant(path.read_text(encoding="utf-8"), m) is None:
            bad[m["id"]] = {"outcome": NOT_FOUND}
    return bad


def rebuild_cost(files):
    """Per file, how many objects of the host build (build/host, if built) depend on it: what a
    mutant of that file costs to rebuild. 1 for files no dependency file names."""
    counts = {f: 0 for f in files}
    build = ROOT / "build" / "host"
    if build.is_dir():
        names = {f: "/" + f for f in files}
        for dep in build.rglob("*.o.d"):
            try:
                text = dep.read_text(errors="replace")
            except OSError:
                continue
            for f, tail in names.items():
                if tail in text:
                    counts[f] += 1
    return {f: max(1, n) for f, n in counts.items()}


def schedule(mutants, jobs, first):
    """Batches of mutants of one file (a few each, for balance): the mutants named by first
    (their files) at the head, then the files cheapest to rebuild first, so that a run cut
    short has tested as many mutants as it could."""
    by_file = {}
    for m in mutants:
        by_file.setdefault(m["file"], []).append(m)
    cost = rebuild_cost(list(by_file))
    per_batch = max(1, min(8, -(-len(mutants) // (jobs * 4))))
    head, tail = [], []
    for f in sorted(by_file, key=lambda f: (cost[f], f)):
        ms = by_file[f]
        pri = [m for m in ms if m["id"] in first]
        rest = [m for m in ms if m["id"] not in first]
        for group, out in ((pri, head), (rest, tail)):
            for i in range(0, len(group), per_batch):
                out.append(group[i:i + per_batch])
    return head + tail


def previous_killers(report_dir):
    """{file: {test name: kills}} from the last report in report_dir, so that a second run
    builds the likely killer of each file first."""
    out = {}
    try:
        data = json.loads((report_dir / "mutation.json").read_text())
    except (OSError, ValueError):
        return out
    for r in data.get("mutants", []):
        for name in r.get("killed_by", []) if r.get("outcome") == KILLED else []:
            per = out.setdefault(r.get("file", ""), {})
            test = name.split(" ")[0]
            per[test] = per.get(test, 0) + 1
    return out


def resumed(report, selected, skip):
    """{id: result} of a report's killed and equivalent verdicts (report: its mutation.json) for
    the selected mutants (not in skip) whose file has the content it had when the verdict was
    taken."""
    try:
        data = json.loads(Path(report).read_text())
    except (OSError, ValueError):
        return {}
    last = {r["id"]: r for r in data.get("mutants", [])}
    # A survivor is always run again: the tests may have changed since (a new test is how a
    # survivor gets killed), and survivors are few. A did-not-build verdict too (its line may
    # have been rewritten).
    final = (KILLED, EQUIVALENT)
    out = {}
    for m in selected:
        r = last.get(m["id"])
        if m["id"] in skip or not r or r.get("outcome") not in final or "file_sha1" not in r:
            continue
        if r.get("expect") != m["expect"]:
            continue
        text = (ROOT / m["file"]).read_text(encoding="utf-8")
        same_mutant = (r.get("pattern"), r.get("replacement")) in ((None, None), (m["pattern"], m["replacement"]))
        if same_mutant and hashlib.sha1(text.encode()).hexdigest() == r["file_sha1"]:
            out[m["id"]] = {k: v for k, v in r.items() if k not in ("id", "file", "expect", "why", "pattern", "replacement")}
            if m["expect"] == "equivalent" and out[m["id"]]["outcome"] == SURVIVED:
                out[m["id"]]["outcome"] = EQUIVALENT
            out[m["id"]]["resumed"] = True
    return out


def summarise(mutants, results):
    counts = {k: 0 for k in (KILLED, SURVIVED, EQUIVALENT, NO_BUILD, NOT_FOUND, NOT_RUN)}
    wrong_equivalent = []
    for m in mutants:
        r = results[m["id"]]
        counts[r["outcome"]] += 1
        if m["expect"] == "equivalent" and r["outcome"] == KILLED:
            wrong_equivalent.append(m["id"])
    killed = sum(1 for m in mutants if m["expect"] == "kill" and results[m["id"]]["outcome"] == KILLED)
    survived = counts[SURVIVED]
    rate = 100.0 * killed / (killed + survived) if killed + survived else 100.0
    return counts, killed, survived, rate, wrong_equivalent


def write_report(mutants, results, summary, elapsed_s, args, report_dir):
    counts, killed, survived, rate, wrong_eq = summary
    report_dir.mkdir(parents=True, exist_ok=True)
    data = {"elapsed_s": round(elapsed_s, 1), "jobs": args.jobs, "counts": counts,
            "kill_rate_percent": round(rate, 1), "killed": killed, "survived": survived,
            "equivalent_killed": wrong_eq,
            "mutants": [dict({k: m[k] for k in ("id", "file", "expect", "why", "pattern", "replacement")}, **results[m["id"]])
                        for m in mutants]}
    (report_dir / "mutation.json").write_text(json.dumps(data, indent=1) + "\n")
    lines = [f"Mutants: {len(mutants)}; killed {counts[KILLED]}, survived {counts[SURVIVED]}, "
             f"equivalent {counts[EQUIVALENT]}, did not build {counts[NO_BUILD]}, pattern not found "
             f"{counts[NOT_FOUND]}" + (f", not run yet {counts[NOT_RUN]}" if counts[NOT_RUN] else "") +
             f". Kill rate {rate:.1f} % ({killed} of {killed + survived} "
             f"non-equivalent mutants that built). {elapsed_s / 60:.1f} min with --jobs {args.jobs}.",
             "", "| id | file | outcome | killed by | why |", "|---|---|---|---|---|"]
    for m in mutants:
        r = results[m["id"]]
        by = ", ".join(r.get("killed_by", [])) or r.get("detail", "")
        why = m["why"].replace("|", "\\|")
        lines.append(f"| {m['id']} | {m['file']} | {r['outcome']} | {by.replace('|', '/')} | {why} |")
    (report_dir / "mutation.md").write_text("\n".join(lines) + "\n")
    return lines[0]


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="mutate.py", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Example: tools/mutate.py --jobs 2 --filter core/src/protocol.cpp")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                   help="parallel workers, each with its own tree copy (default: nproc)")
    p.add_argument("--only", default="", help="comma-separated mutant ids to run")
    p.add_argument("--filter", default="",
                   help="only the mutants of this file (a path or glob relative to the root)")
    p.add_argument("--timeout", type=float, default=300.0,
                   help="seconds the test suite may take per mutant (default 300)")
    p.add_argument("--build-timeout", type=float, default=3600.0,
                   help="seconds a build may take (default 3600)")
    p.add_argument("--work", default=str(ROOT / "build" / "mutation"),
                   help="scratch directory of the worker trees (default build/mutation)")
    p.add_argument("--report", default="", help="directory of mutation.md and mutation.json "
                   "(default: WORK/report)")
    p.add_argument("--min-kill-rate", type=float, default=95.0,
                   help="percent of the non-equivalent mutants that must be killed (default 95)")
    p.add_argument("--targets", default="",
                   help="comma-separated build targets instead of all (with --tests)")
    p.add_argument("--tests", default="", help="ctest -R regex: run only these fast tests")
    p.add_argument("--resume", action="store_true",
                   help="keep the verdicts of the last report (REPORT/mutation.json) for mutants "
                   "whose file is unchanged since, and run only the others")
    p.add_argument("--resume-from", default="", metavar="JSON,...",
                   help="also keep the verdicts of these reports (runs split over time or "
                   "machines; a later file wins); implies --resume")
    p.add_argument("--report-only", action="store_true",
                   help="with --resume/--resume-from: write the table of the kept verdicts (the "
                   "others 'not run yet') and run nothing")
    p.add_argument("--first", default="",
                   help="comma-separated mutant ids to run before the others")
    p.add_argument("--catalogue", default=str(CATALOGUE_DIR), help="catalogue directory")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true",
                      help="only check the catalogue: columns, patterns found, modules covered")
    mode.add_argument("--list", action="store_true", help="list the selected mutants and exit")
    a = p.parse_args(argv)
    if a.jobs < 1:
        p.error("--jobs must be >= 1")
    if a.timeout <= 0 or a.build_timeout <= 0:
        p.error("timeouts must be > 0")
    a.targets = [t for t in a.targets.split(",") if t]
    a.work = str(Path(a.work).resolve())
    return a


def main(argv):
    args = parse_args(argv)
    try:
        mutants = load_catalogue(Path(args.catalogue))
    except UsageError as e:
        log(f"mutate.py: {e}")
        return 2
    known = {m["id"] for m in mutants}
    only = [x for x in args.only.split(",") if x]
    unknown = [x for x in only if x not in known]
    if unknown:
        log(f"mutate.py: unknown mutant id(s): {', '.join(unknown)}")
        return 2
    selected = [m for m in mutants if (not only or m["id"] in only) and
                (not args.filter or fnmatch.fnmatch(m["file"], args.filter))]
    if not selected:
        log("mutate.py: no mutant selected")
        return 2

    if args.list:
        for m in selected:
            print(f"{m['id']}\t{m['file']}\t{m['expect']}\t{m['why']}")
        return 0

    if args.check:
        bad = check_patterns(selected)
        for mid in bad:
            m = next(x for x in selected if x["id"] == mid)
            log(f"{m['where']}: {mid}: pattern not found in {m['file']} "
                f"(occurrence {m['occurrence']} of {m['pattern']!r}): refresh the catalogue")
        problems = []
        if not only and not args.filter and MODULES_FILE.exists():
            counts, problems = coverage(mutants, load_modules(MODULES_FILE))
            for pr in problems:
                log(pr)
        n_eq = sum(1 for m in selected if m["expect"] == "equivalent")
        print(f"{len(selected)} mutants ({n_eq} equivalent), {len(bad)} not found, "
              f"{len(problems)} coverage problems", flush=True)
        return 1 if bad or problems else 0

    report_dir = Path(args.report) if args.report else Path(args.work) / "report"
    results = check_patterns(selected)
    if args.resume or args.resume_from:
        sources = [report_dir / "mutation.json"] + [Path(x) for x in args.resume_from.split(",") if x]
        for src in sources[1:]:
            if not src.is_file():
                log(f"mutate.py: --resume-from {src}: no such file")
                return 2
        kept = {}
        for src in sources:
            kept.update(resumed(src, selected, results))
        log(f"mutate.py: --resume keeps {len(kept)} verdicts of {', '.join(map(str, sources))}")
        results.update(kept)
    runnable = [m for m in selected if m["id"] not in results]
    if args.report_only:
        partial = {m["id"]: results.get(m["id"], {"outcome": NOT_RUN}) for m in selected}
        print(write_report(selected, partial, summarise(selected, partial), 0.0, args, report_dir))
        print(f"report: {report_dir / 'mutation.md'}, {report_dir / 'mutation.json'}")
        return 0
    if not runnable:
        log("mutate.py: nothing left to run")
    jobs = max(1, min(args.jobs, len(runnable)))
    args.jobs = jobs
    build_jobs = max(1, (os.cpu_count() or 1) // jobs)
    started = time.monotonic()
    n_missing = sum(1 for r in results.values() if r["outcome"] == NOT_FOUND)
    log(f"mutate.py: {len(selected)} mutants ({n_missing} pattern not found, "
        f"{len(selected) - len(runnable) - n_missing} resumed), {len(runnable)} to run, "
        f"{jobs} workers, work dir {args.work}")

    batches = queue.Queue()
    first = {x for x in args.first.split(",") if x}
    for b in schedule(runnable, jobs, first):
        batches.put(b)
    lock = threading.Lock()
    done = [len(results)]
    errors = []

    def work(w):
        err = w.prepare()
        if err:
            with lock:
                errors.append(f"worker {w.index}: {err}")
            return
        pending = None
        while not errors:
            try:
                batch = batches.get_nowait()
            except queue.Empty:
                break
            for m in batch:
                t0 = time.monotonic()
                res, pending = w.mutate(m, pending)
                with lock:
                    results[m["id"]] = res
                    done[0] += 1
                    partial = {x["id"]: results.get(x["id"], {"outcome": NOT_RUN}) for x in selected}
                    write_report(selected, partial, summarise(selected, partial),
                                 time.monotonic() - started, args, report_dir)
                    by = f" by {', '.join(res['killed_by'])}" if res.get("killed_by") else ""
                    log(f"[{done[0]:3d}/{len(selected)}] {m['id']}: {res['outcome']}{by} "
                        f"({time.monotonic() - t0:.0f} s, worker {w.index})")
        w.finish(pending)

    workers = [Worker(i, args, build_jobs) for i in range(jobs if runnable else 0)]
    killers, killers_lock = previous_killers(report_dir), threading.Lock()
    for w in workers:
        w.killers, w.killers_lock = killers, killers_lock
    threads = [threading.Thread(target=work, args=(w,)) for w in workers]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors:
        for e in errors:
            log(f"mutate.py: {e}")
        return 1
    elapsed = time.monotonic() - started
    summary = summarise(selected, results)
    headline = write_report(selected, results, summary, elapsed, args, report_dir)
    print(headline)
    print(f"report: {report_dir / 'mutation.md'}, {report_dir / 'mutation.json'}")
    counts, killed, survived, rate, wrong_eq = summary
    ok = True
    for m in selected:
        r = results[m["id"]]
        if r["outcome"] == NOT_FOUND:
            log(f"{m['where']}: {m['id']}: pattern not found in {m['file']}: refresh the catalogue")
            ok = False
        elif r["outcome"] == SURVIVED:
            log(f"survived: {m['id']} ({m['file']}): {m['why']}")
    for mid in wrong_eq:
        log(f"mutate.py: {mid} is listed as equivalent but was killed: fix the catalogue")
        ok = False
    if rate < args.min_kill_rate:
        log(f"mutate.py: kill rate {rate:.1f} % is below {args.min_kill_rate} %")
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except KeyboardInterrupt:
        sys.exit(130)
