#!/usr/bin/env python3
"""gltf.validator_agreement: the loader's verdict on every corpus file against Khronos' glTF-Validator.

Usage: validator_agreement.py ECLAT CORPUS_DIR DOCS_GLTF_MD

Reads CORPUS_DIR/validator-reports.json (committed; written by tools/gltf-corpus/validate.mjs),
runs `eclat info FILE` on each file and checks, per file:
  validator-valid (0 errors)  -> exit 0, and every warning printed starts with a JSON pointer;
                                 or a refusal (exit 2) naming the pointer of an issue whose code
                                 docs/gltf.md lists under "Valid files Éclat refuses" (the
                                 validator names the extension where it is used, we where required);
  validator errors            -> each error not in docs/gltf.md's "Errors harmless here" table is
                                 reported: a refusal (exit 2) whose pointer is the validator's, a
                                 parent of it or inside it, for one of its errors or warnings; or, when the
                                 file loads, a warning with such a pointer for every error.
Never a crash, a hang or another exit code. A file in docs/gltf.md's "Known disagreements"
table is counted apart (and fails the test once it agrees, so the table stays true). Prints one
line per file and a summary.
"""
import concurrent.futures
import json
import os
import re
import subprocess
import sys

TIMEOUT_S = 60


def doc_tables(path):
    """{"harmless": {code: row}, "refused": {code: row}, "known": {file: row}}: the rows of
    docs/gltf.md's tables "Errors harmless here", "Valid files Éclat refuses" and "Known
    disagreements", keyed by their first cell."""
    tables = {"harmless": {}, "refused": {}, "known": {}}
    current = None
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("#"):
                current = ("harmless" if "Errors harmless here" in line else
                           "refused" if "Valid files Éclat refuses" in line else
                           "known" if "Known disagreements" in line else None)
                continue
            m = re.match(r"\|\s*`([A-Za-z0-9_.-]+)`\s*\|", line)
            if current and m:
                tables[current][m.group(1)] = line.strip()
    return tables


def related(ours, theirs):
    """Our pointer names theirs, a parent of it, or a place inside it (segment-wise). A message
    without a pointer names no place, unless the validator's names none either (a JSON error)."""
    if not ours:
        return not theirs
    a = [s for s in ours.split("/") if s]
    b = [s for s in theirs.split("/") if s]
    n = min(len(a), len(b))
    return a[:n] == b[:n]


POINTER = re.compile(r"^(/[^:\s]*):")


def run_info(eclat, path):
    """(exit code, [pointers the error names, its leading one first] or None, error text, [warning lines])."""
    try:
        p = subprocess.run([eclat, "info", path], capture_output=True, text=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return None, None, "timed out after %d s" % TIMEOUT_S, []
    error_pointer, error_text, quoted = None, "", []
    for line in p.stderr.splitlines():
        if line.startswith("eclat: error: "):
            error_text = line
            rest = line[len("eclat: error: "):]
            if rest.startswith(path):
                rest = rest[len(path):]
            rest = re.sub(r"^:\d+:\d+", "", rest)
            m = POINTER.match(rest[2:] if rest.startswith(": ") else rest)
            error_pointer = m.group(1) if m else ""
            # "(/accessors/0)" in the message: the object a reference leads to, named as well
            quoted = re.findall(r"\((/[^\s()]+)\)", rest)
    warnings, in_warnings = [], False
    for line in p.stdout.splitlines():
        if re.match(r"^  warnings \d+$", line):
            in_warnings = True
            continue
        if in_warnings:
            if line.startswith("    "):
                warnings.append(line[4:])
            else:
                in_warnings = False
    pointers = None if error_pointer is None else [error_pointer] + quoted
    return p.returncode, pointers, error_text or p.stderr.strip()[-300:], warnings


def verdict(report, rc, error_pointers, error_text, warnings, tables):
    """(agrees, explanation)."""
    if rc is None:
        return False, error_text
    if rc not in (0, 2):
        return False, "exit %d (a crash?): %s" % (rc, error_text)
    warning_pointers = [m.group(1) for m in (POINTER.match(w) for w in warnings) if m]
    if rc == 0 and len(warning_pointers) != len(warnings):
        return False, "a warning names no pointer: %s" % [w for w in warnings if not POINTER.match(w)]
    errors = [i for i in report["issues"] if i["severity"] == 0]
    if not errors:
        if rc == 0:
            return True, "valid, loads (%d warnings)" % len(warnings)
        for i in report["issues"]:
            if i["code"] in tables["refused"] and error_pointers and error_pointers[0]:
                return True, "valid, refused as documented for %s: %s" % (i["code"], error_text)
        return False, "valid but refused: %s" % error_text
    reported = [i for i in errors if i["code"] not in tables["harmless"]]
    if rc == 2:
        if error_pointers is None:
            return False, "refused without a message on stderr"
        error_pointer = error_pointers[0]
        # The refusal names one of the validator's errors or warnings (its warning often names
        # the cause, e.g. an invalid componentType, its error the primitive that uses it).
        named = [i for i in report["issues"] if i["severity"] <= 1]
        if any(related(ours, i["pointer"]) for ours in error_pointers for i in named):
            return True, "refused at %s" % (error_pointer or "(the file)")
        return False, "refused at %s, validator's errors at %s" % (
            error_pointer or "(no pointer)", sorted({i["pointer"] for i in named}))
    missing = [i for i in reported if not any(related(w, i["pointer"]) for w in warning_pointers)]
    if missing:
        return False, "loads without a warning for %s" % ", ".join(
            "%s at %s" % (i["code"], i["pointer"]) for i in missing)
    harmless = sorted({i["code"] for i in errors if i["code"] in tables["harmless"]})
    return True, "loads, warned" + (" (harmless here: %s)" % ", ".join(harmless) if harmless else "")


def main():
    eclat, corpus, docs = sys.argv[1:4]
    with open(os.path.join(corpus, "validator-reports.json"), encoding="utf-8") as f:
        reports = json.load(f)
    tables = doc_tables(docs)
    if not tables["harmless"]:
        print("no 'Errors harmless here' table found in %s" % docs)
        return 1
    files = reports["files"]
    on_disk = sorted(n for n in os.listdir(corpus) if n.endswith((".gltf", ".glb")))
    if on_disk != sorted(files):
        print("validator-reports.json does not list exactly the corpus files: rerun tools/gltf-corpus/validate.mjs")
        return 1
    agree = disagree = valid = known = 0
    names = sorted(files)
    # One eclat process per file, as many at once as there are cores (each is single-threaded
    # for these tiny files); results printed in name order.
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        runs = list(pool.map(lambda n: run_info(eclat, os.path.join(corpus, n)), names))
    for name, (rc, pointers, text, warnings) in zip(names, runs):
        report = files[name]
        valid += report["errors"] == 0
        ok, why = verdict(report, rc, pointers, text, warnings, tables)
        if name in tables["known"]:
            # A documented open disagreement; once it agrees the docs must lose the row.
            known += not ok
            disagree += ok
            print("%s %s: %s" % ("KNOWN   " if not ok else "STALE   ", name,
                                 why if not ok else "agrees now: remove it from docs/gltf.md's known disagreements"))
            continue
        agree += ok
        disagree += not ok
        print("%s %s: %s" % ("agree   " if ok else "DISAGREE", name, why))
    print("validator agreement (%s): %d files (%d valid, %d with errors), %d agree, %d disagree, "
          "%d known disagreements (docs/gltf.md)" % (reports["validator"], len(files), valid, len(files) - valid,
                                                     agree, disagree, known))
    return 0 if disagree == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
