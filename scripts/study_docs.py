#!/usr/bin/env python3
"""What docs/ shows of the study, made from the run summaries committed under docs/study/: every
picture of docs/images, and the tables of docs/study.md between its study_docs markers (the report's
systems, findings and bodies-at-birth tables, as `report.py --summaries` prints them).
docs/images/SOURCES records the SHA-256 of each input (the summaries, the report's code, this
file) and of each picture made.

    scripts/study_docs.py           make the pictures and the tables again (`make study-docs`)
    scripts/study_docs.py --check   exit 1 naming what changed since they were made: a summary
                                    added, changed or gone, the report's code, a picture, a table

`make test` runs the check (test/test_study_docs.py), so the docs never show a run, a number or a
drawing that is no longer the repository's.
"""
import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
SOURCES = "docs/images/SOURCES"
REPORT = "lamarck_evolution/scripts/report.py"
REPORT_CODE = "lamarck_evolution/src/lamarck_report"
STUDY_PAGE = "docs/study.md"
# The tables of the report's summary.md that docs/study.md shows: name -> the heading above it.
TABLES = {
    "systems": "## Systems",
    "findings": "## The paper's findings, one by one",
    "bodies": "### Bodies at birth",
}
BEGIN = "<!-- study_docs: %s %s -->"
END = "<!-- study_docs: end -->"
BEGIN_LINE = re.compile("^" + re.escape(BEGIN).replace("%s", r"(\S+)") + "$")
# A paragraph of docs/study.md that quotes a directory's tables: every number in it must be one of
# theirs (rounded as written), so the answer a reader quotes cannot drift from the tables.
QUOTED = "quoted"
NUMBER = re.compile(r"(?<![\w.])[-+]?\d[\d,]*(?:\.\d+)?(?:e[-+]?\d+)?(?![\w])")

# Per directory of run summaries: the report's figure -> the picture in docs/images.
FIGURES = {
    "docs/study/pilot": {
        "fitness_mean_max.png": "docs/images/study/pilot_fitness_mean_max.png",
        "newborn_fitness_before.png": "docs/images/study/pilot_newborn_fitness_before.png",
        "inheritance_gain.png": "docs/images/study/pilot_inheritance_gain.png",
        "diversity.png": "docs/images/study/pilot_diversity.png",
        "tree_distance_vs_fitness.png": "docs/images/study/pilot_tree_distance_vs_fitness.png",
    },
    "docs/study/pilot_code": {
        "fitness_mean_max.png": "docs/images/study/pilot_code_fitness_mean_max.png",
        "newborn_fitness_before.png": "docs/images/study/pilot_code_newborn_fitness_before.png",
        "inheritance_gain.png": "docs/images/study/pilot_code_inheritance_gain.png",
        "diversity.png": "docs/images/study/pilot_code_diversity.png",
        "tree_distance_vs_fitness.png": "docs/images/study/pilot_code_tree_distance_vs_fitness.png",
    },
}


def digest(path):
    with open(os.path.join(ROOT, path), "rb") as stream:
        return hashlib.sha256(stream.read()).hexdigest()


def summaries(directory):
    return sorted(os.path.join(directory, name) for name in os.listdir(os.path.join(ROOT, directory))
                  if name.endswith(".json"))


def inputs():
    """Every file the pictures are made from, as paths relative to the repository."""
    code = sorted(os.path.join(REPORT_CODE, name) for name in os.listdir(os.path.join(ROOT, REPORT_CODE))
                  if name.endswith(".py"))
    files = [os.path.relpath(os.path.abspath(__file__), ROOT), REPORT] + code
    for directory in FIGURES:
        files += summaries(directory)
    return files


def pictures():
    return sorted(p for figures in FIGURES.values() for p in figures.values())


def report(directory, out):
    """Runs the report of a directory of summaries into `out`; returns its summary.md's tables."""
    if not summaries(directory):
        raise SystemExit("study_docs: no run summaries in %s" % directory)
    done = subprocess.run([sys.executable, os.path.join(ROOT, REPORT), "--summaries", os.path.join(ROOT, directory),
                           "--out", out, "--no-pictures"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise SystemExit("study_docs: the report of %s failed:\n%s" % (directory, done.stderr))
    with open(os.path.join(out, "summary.md")) as stream:
        return tables(stream.read())


def tables(markdown):
    """The TABLES of a report's summary.md: name -> the table's lines (the first table below its heading)."""
    lines = markdown.splitlines()
    found = {}
    for name, heading in TABLES.items():
        start = next(i for i, line in enumerate(lines) if line.startswith(heading))
        first = next(i for i in range(start + 1, len(lines)) if lines[i].startswith("|"))
        last = next((i for i in range(first, len(lines)) if not lines[i].startswith("|")), len(lines))
        found[name] = lines[first:last]
    return found


def marked_blocks(text):
    """The lines docs/study.md holds between its markers: (directory, name) -> lines. A section may
    quote its tables in several places: its QUOTED blocks are joined, in page order."""
    lines = text.splitlines()
    shown = {}
    for i, line in enumerate(lines):
        marker = BEGIN_LINE.match(line)
        if marker:
            end = lines.index(END, i)
            before = shown.get(marker.groups())
            if before is not None and marker.group(2) != QUOTED:
                raise ValueError("%s holds two %s tables of %s" % (STUDY_PAGE, marker.group(2), marker.group(1)))
            shown[marker.groups()] = (before + [""] if before else []) + lines[i + 1:end]
    return shown


def page_tables(text):
    """The report's tables docs/study.md shows: (directory, name) -> lines."""
    return {key: lines for key, lines in marked_blocks(text).items() if key[1] in TABLES}


def numbers(text):
    """The numbers of a text as (value, decimals): "-0.042" -> (-0.042, 3), "1,505" -> (1505.0, 0),
    "1.62e-07" -> (1.62e-07, 9)."""
    found = []
    for match in NUMBER.finditer(text.replace("\u2212", "-")):
        written = match.group().replace(",", "")
        mantissa, _, exponent = written.partition("e")
        found.append((float(written), len(mantissa.partition(".")[2]) - int(exponent or 0)))
    return found


def unquoted_numbers(text):
    """Per directory, the numbers of its quoted paragraph (a QUOTED block) that none of its tables on
    the page shows, at the paragraph's rounding: "0.334" quotes a table's 0.3338, "219" its 219."""
    tables_shown = page_tables(text)
    missing = {}
    for (directory, name), lines in marked_blocks(text).items():
        if name != QUOTED:
            continue
        shown = [value for key, table in tables_shown.items() if key[0] == directory
                 for value, _ in numbers("\n".join(table))]
        missing[directory] = [number for number, decimals in numbers("\n".join(lines))
                              if not any(abs(number - value) <= 0.5 * 10 ** -decimals * (1 + 1e-9) for value in shown)]
    return missing


def write_tables(text, directory, made):
    """docs/study.md's text with the tables between its markers for `directory` replaced by `made`."""
    lines = text.splitlines()
    for name, table in made.items():
        begin = BEGIN % (directory, name)
        if begin in lines:
            i = lines.index(begin)
            lines[i + 1:lines.index(END, i)] = table
    return "\n".join(lines) + "\n"


def make():
    with open(os.path.join(ROOT, STUDY_PAGE)) as stream:
        page = stream.read()
    for directory, figures in FIGURES.items():
        with tempfile.TemporaryDirectory() as out:
            page = write_tables(page, directory, report(directory, out))
            for figure, picture in figures.items():
                os.makedirs(os.path.dirname(os.path.join(ROOT, picture)), exist_ok=True)
                shutil.copyfile(os.path.join(out, figure), os.path.join(ROOT, picture))
    with open(os.path.join(ROOT, STUDY_PAGE), "w") as stream:
        stream.write(page)
    lines = ["# Written by scripts/study_docs.py: the inputs of docs/images' pictures and docs/study.md's tables,"
             " and what they made."]
    lines += ["input %s %s" % (digest(p), p) for p in inputs()]
    lines += ["picture %s %s" % (digest(p), p) for p in pictures()]
    lines += ["table %s %s:%s" % (table_digest(table), *key) for key, table in sorted(page_tables(page).items())]
    with open(os.path.join(ROOT, SOURCES), "w") as stream:
        stream.write("\n".join(lines) + "\n")
    print("study_docs: %d pictures from %d inputs; %s written" % (len(pictures()), len(inputs()), SOURCES))


def table_digest(lines):
    return hashlib.sha256("\n".join(lines).encode()).hexdigest()


def stale():
    """What differs from docs/images/SOURCES, one line each (empty: the pictures are current)."""
    try:
        with open(os.path.join(ROOT, SOURCES)) as stream:
            recorded = [line.split() for line in stream if line.strip() and not line.startswith("#")]
    except OSError:
        return ["%s is missing" % SOURCES]
    found = {kind: {path: sha for k, sha, path in recorded if k == kind} for kind in ("input", "picture", "table")}
    problems = []
    for kind, now in (("input", inputs()), ("picture", pictures())):
        for path in now:
            if path not in found[kind]:
                problems.append("%s %s is new" % (kind, path))
            elif not os.path.exists(os.path.join(ROOT, path)):
                problems.append("%s %s is gone" % (kind, path))
            elif digest(path) != found[kind][path]:
                problems.append("%s %s has changed" % (kind, path))
        problems += ["%s %s is gone" % (kind, path) for path in found[kind] if path not in now]
    with open(os.path.join(ROOT, STUDY_PAGE)) as stream:
        page = stream.read()
    shown = {"%s:%s" % key: table_digest(lines) for key, lines in page_tables(page).items()}
    for key, sha in shown.items():
        if found["table"].get(key) != sha:
            problems.append("table %s of %s is not the one made" % (key, STUDY_PAGE))
    for directory, missing in unquoted_numbers(page).items():
        problems += ["the %s paragraph of %s in %s says %g, which none of its tables shows"
                     % (QUOTED, directory, STUDY_PAGE, number) for number in missing]
    problems += ["table %s is gone from %s" % (key, STUDY_PAGE) for key in found["table"] if key not in shown]
    listed = set(pictures())
    for directory, _, names in os.walk(os.path.join(ROOT, "docs", "images")):
        for name in names:
            path = os.path.relpath(os.path.join(directory, name), ROOT)
            if name.endswith(".png") and path not in listed:
                problems.append("picture %s is not made by scripts/study_docs.py" % path)
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="say what changed since the pictures were made")
    args = parser.parse_args()
    if not args.check:
        make()
        return 0
    problems = stale()
    for line in problems:
        print("study_docs: %s" % line)
    if problems:
        print("study_docs: the pictures of docs/ are not those of today's inputs: run `make study-docs`")
        return 1
    print("study_docs: %d pictures, made from today's %d inputs" % (len(pictures()), len(inputs())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
