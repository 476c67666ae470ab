#!/usr/bin/env python3
"""The mutation run: plants each mutant of tests/mutants/mutants.json alone in a scratch copy of
the tree, rebuilds what it touches and runs core_tests and headless_tests on it.

A mutant is killed when a suite fails (or times out), survives when both pass, and is no longer
applicable when its text is not found exactly once or the mutated tree does not compile. The
scratch copy (build-mutants/ by default) is configured and built once; later mutants and later
runs rebuild incrementally (with ccache when it is installed). Not part of CI: it takes a while.

    python3 tests/mutants/run_mutants.py [--only ID,ID] [--scratch DIR] [--list]
    python3 tests/mutants/run_mutants.py --check-texts   # CTest's check, no build: each
        mutant's text is found exactly once in its file, so no mutant silently stops applying
"""

import argparse
import datetime
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MUTANTS = os.path.join(ROOT, "tests", "mutants", "mutants.json")
# The fuzz and window tests are left out: they live in other binaries.
CORE = "core_tests"
HEADLESS = "headless_tests"


def log(message):
    print(message, flush=True)


def run(command, cwd, timeout=None, env=None):
    """(exit code or None on timeout, combined output)."""
    try:
        done = subprocess.run(command, cwd=cwd, env=env, timeout=timeout, text=True,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        return done.returncode, done.stdout
    except subprocess.TimeoutExpired as expired:
        output = expired.stdout or ""
        if isinstance(output, bytes):
            output = output.decode(errors="replace")
        return None, output


def tracked_files():
    out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True,
                         stdout=subprocess.PIPE).stdout.decode()
    return [f for f in out.split("\0") if f]


def sync_tree(tree):
    """Copies the tracked files into `tree`, rewriting only those whose content differs, so that
    the scratch build stays incremental across runs; files an earlier run copied that are no
    longer tracked are removed (the CMake globs would still pick them up)."""
    files = tracked_files()
    manifest = os.path.join(tree, ".mutants-manifest")
    if os.path.isfile(manifest):
        with open(manifest, encoding="utf-8") as f:
            stale = set(f.read().split("\0")) - set(files) - {""}
        for relative in stale:
            if os.path.isfile(os.path.join(tree, relative)):
                os.remove(os.path.join(tree, relative))
    for relative in files:
        source = os.path.join(ROOT, relative)
        target = os.path.join(tree, relative)
        if not os.path.isfile(source):
            continue
        with open(source, "rb") as f:
            content = f.read()
        if os.path.isfile(target):
            with open(target, "rb") as f:
                if f.read() == content:
                    continue
        os.makedirs(os.path.dirname(target), exist_ok=True)
        with open(target, "wb") as f:
            f.write(content)
        shutil.copymode(source, target)
    with open(manifest, "w", encoding="utf-8") as f:
        f.write("\0".join(files))


def cmake_env():
    env = dict(os.environ)
    # Paths relative to the checkout's parent, so that ccache shares objects with the checkout.
    env.setdefault("CCACHE_BASEDIR", os.path.dirname(ROOT))
    return env


def configure(tree, build, jobs):
    arguments = ["cmake", "-S", tree, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                 # A mutant that only draws a warning must still be tested.
                 "-DCOCOTTE_WERROR=OFF"]
    if shutil.which("ccache"):
        arguments += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
    code, output = run(arguments, tree, env=cmake_env())
    if code != 0:
        sys.exit("configuring the scratch tree failed:\n" + output[-4000:])


def build_targets(build, targets, jobs):
    return run(["cmake", "--build", build, "-j", str(jobs), "--target", *targets], build,
               env=cmake_env())


def first_failure(output):
    for line in output.splitlines():
        if line.startswith("[  FAILED  ]") and "listed below" not in line:
            return line[len("[  FAILED  ]"):].strip().split(" (")[0]
    return None


def run_suite(build, suite, timeout, shards):
    """('pass' | 'fail' | 'timeout', detail). The suite runs as `shards` GoogleTest shards side
    by side; the first failure stops the others."""
    binary = os.path.join(build, "tests", suite)
    processes = []
    for index in range(shards):
        env = dict(os.environ, GTEST_TOTAL_SHARDS=str(shards), GTEST_SHARD_INDEX=str(index))
        # A file, not a pipe: a chatty test must never block on a full pipe.
        log_file = tempfile.TemporaryFile(mode="w+")
        process = subprocess.Popen(
            [binary, "--gtest_fail_fast", "--gtest_brief=1"], cwd=os.path.dirname(binary),
            env=env, stdout=log_file, stderr=subprocess.STDOUT, start_new_session=True)
        process.log_file = log_file
        processes.append(process)
    deadline = time.time() + timeout
    verdict, detail = "pass", ""
    try:
        while processes:
            for process in list(processes):
                if process.poll() is None:
                    continue
                processes.remove(process)
                process.log_file.seek(0)
                output = process.log_file.read()
                if process.returncode != 0:
                    verdict = "fail"
                    detail = first_failure(output) or (
                        "%s exited with %d" % (suite, process.returncode))
                    return verdict, detail
            if processes and time.time() > deadline:
                return "timeout", suite + " timed out after %d s" % timeout
            time.sleep(0.2)
        return verdict, detail
    finally:
        for process in processes:
            try:
                os.killpg(process.pid, 9)
            except ProcessLookupError:
                pass
            process.wait()


def suites_for(path):
    """The suites a mutant of `path` can affect, cheapest first."""
    if path.startswith("core/"):
        return [(CORE, [CORE]), (HEADLESS, ["cocotte", HEADLESS])]
    return [(HEADLESS, ["cocotte", HEADLESS])]


def test_mutant(mutant, tree, build, jobs, timeouts):
    path = os.path.join(tree, mutant["file"])
    if not os.path.isfile(path):
        return "not applicable", "file not found"
    with open(path, encoding="utf-8") as f:
        original = f.read()
    count = original.count(mutant["original"])
    if count != 1:
        return "not applicable", ("text not found" if count == 0
                                  else "text found %d times" % count)
    with open(path, "w", encoding="utf-8") as f:
        f.write(original.replace(mutant["original"], mutant["replacement"]))
    try:
        for suite, targets in suites_for(mutant["file"]):
            code, output = build_targets(build, targets, jobs)
            if code != 0:
                errors = [l for l in output.splitlines() if "error" in l]
                return "not applicable", "does not compile: " + (errors[0] if errors else "?")[:160]
            verdict, detail = run_suite(build, suite, timeouts[suite], jobs)
            if verdict != "pass":
                return "killed", detail
        return "survived", ""
    finally:
        with open(path, "w", encoding="utf-8") as f:
            f.write(original)


def check_texts(mutants):
    """Exit status 1, naming each mutant, when its text is not found exactly once in the source
    (an edit moved it) or its replacement is its text: such a mutant would plant nothing."""
    broken = []
    for m in mutants:
        path = os.path.join(ROOT, m["file"])
        if not os.path.isfile(path):
            broken.append("%s: %s: file not found" % (m["id"], m["file"]))
            continue
        with open(path, encoding="utf-8") as f:
            count = f.read().count(m["original"])
        if count != 1:
            broken.append("%s: %s: its text is found %d times, not once" % (m["id"], m["file"], count))
        elif m["replacement"] == m["original"]:
            broken.append("%s: %s: its replacement is its text" % (m["id"], m["file"]))
    for line in broken:
        log(line)
    log("%d of %d mutants apply" % (len(mutants) - len(broken), len(mutants)))
    return 1 if broken else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scratch", default=os.path.join(ROOT, "build-mutants"))
    parser.add_argument("--only", default="", help="comma-separated mutant ids")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--list", action="store_true", help="list the mutants and stop")
    parser.add_argument("--check-texts", action="store_true",
                        help="only check that each mutant's text is found once in its file")
    parser.add_argument("--results", default="", help="also write the results as JSON here")
    arguments = parser.parse_args()

    with open(MUTANTS, encoding="utf-8") as f:
        mutants = json.load(f)
    ids = [m["id"] for m in mutants]
    if len(set(ids)) != len(ids):
        sys.exit("mutants.json: duplicate ids")
    if arguments.only:
        wanted = set(arguments.only.split(","))
        unknown = wanted - set(ids)
        if unknown:
            sys.exit("unknown mutant ids: " + ", ".join(sorted(unknown)))
        mutants = [m for m in mutants if m["id"] in wanted]
    if arguments.check_texts:
        return check_texts(mutants)
    if arguments.list:
        for m in mutants:
            log("%-28s %-36s %s" % (m["id"], m["file"], m["rule"]))
        return 0

    tree = os.path.join(arguments.scratch, "tree")
    build = os.path.join(tree, "build")
    started = time.time()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, text=True,
                            stdout=subprocess.PIPE).stdout.strip()
    log("mutation run at %s, commit %s, %d mutants, scratch %s" %
        (datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), commit, len(mutants), tree))
    sync_tree(tree)
    if not os.path.isfile(os.path.join(build, "CMakeCache.txt")):
        configure(tree, build, arguments.jobs)
    log("building the unmutated scratch tree ...")
    code, output = build_targets(build, ["cocotte", CORE, HEADLESS], arguments.jobs)
    if code != 0:
        sys.exit("the unmutated tree does not build:\n" + output[-4000:])
    timeouts = {}
    for suite in (CORE, HEADLESS):
        begin = time.time()
        verdict, detail = run_suite(build, suite, 1800, arguments.jobs)
        if verdict != "pass":
            sys.exit("the unmutated tree fails %s: %s" % (suite, detail))
        # Generous: a mutant may slow the learner down without breaking it.
        timeouts[suite] = max(120, int(10 * (time.time() - begin)))
    log("baseline passes (timeouts: %s)" %
        ", ".join("%s %d s" % item for item in timeouts.items()))

    results = []
    for index, mutant in enumerate(mutants, 1):
        begin = time.time()
        verdict, detail = test_mutant(mutant, tree, build, arguments.jobs, timeouts)
        results.append({"id": mutant["id"], "file": mutant["file"], "rule": mutant["rule"],
                        "verdict": verdict, "detail": detail})
        log("[%2d/%d] %-28s %-15s %s (%.0f s)" % (index, len(mutants), mutant["id"], verdict,
                                                 detail, time.time() - begin))
    # Leave the scratch build matching the unmutated tree.
    build_targets(build, ["cocotte", CORE, HEADLESS], arguments.jobs)

    killed = [r for r in results if r["verdict"] == "killed"]
    survived = [r for r in results if r["verdict"] == "survived"]
    inapplicable = [r for r in results if r["verdict"] == "not applicable"]
    applicable = len(killed) + len(survived)
    score = 100.0 * len(killed) / applicable if applicable else 0.0
    log("")
    log("killed %d, survived %d, not applicable %d; score %d/%d = %.1f %% (%.0f min)" %
        (len(killed), len(survived), len(inapplicable), len(killed), applicable, score,
         (time.time() - started) / 60))
    for r in survived:
        log("  survived: %s (%s): %s" % (r["id"], r["file"], r["rule"]))
    for r in inapplicable:
        log("  not applicable: %s (%s): %s" % (r["id"], r["file"], r["detail"]))
    if arguments.results:
        with open(arguments.results, "w", encoding="utf-8") as f:
            json.dump({"commit": commit, "results": results, "score": score}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
