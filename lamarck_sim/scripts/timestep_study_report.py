#!/usr/bin/env python3
"""The statistics of the physics timestep study: the markdown tables and the choice line.

    timestep_study_report.py STUDY.csv

Reads the CSV that the timestep_study program writes (every robot at every setting; see
docs/timestep_study.md) and compares each setting with the reference over the robots stable in
both: Spearman's rank correlation of their fitness values (scipy.stats.spearmanr, average ranks
for ties), the median and largest |F - F_ref| (numpy.median), the unstable robots and the median
single-threaded cost of an evaluation. A setting passes when
  (a) Spearman's rank correlation with the reference is at least 0.95,
  (b) the median |F - F_ref| is at most min(3 x noise floor, 0.05), where the noise floor is the
      median |F - F_ref| of the setting whose role is "noise",
  (c) no robot's simulation went unstable;
the fastest passing setting is the choice. Each setting whose role is "armature_reference" is
also the reference of a second table (for information) of the settings at its armature.

The tables go to stdout, ending with "choice: timestep X integrator Y armature Z"; robots whose
reference is unstable are named on stderr. Exit status 0 with a choice, 1 when no setting passed,
2 for a CSV that cannot be read.
"""
import argparse
import csv
import math
import sys
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, TextIO

import numpy as np
from scipy import stats

MIN_SPEARMAN = 0.95           # criterion (a)
NOISE_FACTOR = 3.0            # criterion (b): median |dF| <= min(3 noise floor, 0.05)
MAX_MEDIAN_DIFFERENCE = 0.05
FLOWN_OFF = 10.0              # m: a core this far from the start has blown up (not a criterion)

ROLES = ("reference", "noise", "armature_reference", "candidate")
COLUMNS = ("setting", "role", "timestep", "integrator", "armature", "robot", "origin", "modules", "hinges",
           "fitness", "distance", "stable", "seconds", "problem")
# The study's facts that are no robot's: "# key: value" lines before the header.
META_KEYS = ("seed", "threads", "duration", "config", "bodies_screened", "brains_per_body", "moving_distance",
             "screen_timestep", "screen_integrator")


class StudyError(ValueError):
    """A CSV that is not a whole timestep study."""


def number(value: float) -> str:
    """A number as the study's program prints it (C++ ostream's default, six significant digits)."""
    return "%g" % value


def fixed(value: float, digits: int) -> str:
    return "%.*f" % (digits, value) if math.isfinite(value) else "n/a"


@dataclass(frozen=True)
class Setting:
    timestep: float
    integrator: str
    armature: float
    role: str

    def label(self) -> str:
        text = "%s %s s" % (self.integrator, number(self.timestep))
        if self.armature > 0.0:
            text += ", armature %s" % number(self.armature)
        return text


@dataclass(frozen=True)
class Outcome:
    robot: str
    origin: str
    fitness: float
    distance: float
    stable: bool
    seconds: float
    problem: str


@dataclass
class Study:
    meta: Dict[str, str]
    settings: List[Setting]
    outcomes: List[List[Outcome]]  # per setting, the robots in the same order

    def index(self, role: str) -> int:
        found = [s for s, setting in enumerate(self.settings) if setting.role == role]
        if len(found) != 1:
            raise StudyError("%d settings have the role %r; the study needs one" % (len(found), role))
        return found[0]


def read_study(stream: TextIO) -> Study:
    meta: Dict[str, str] = {}
    lines = []
    for line in stream:
        if line.startswith("#"):
            key, sep, value = line[1:].partition(":")
            if sep:
                meta[key.strip()] = value.strip()
        elif line.strip():
            lines.append(line)
    missing = [k for k in META_KEYS if k not in meta]
    if missing:
        raise StudyError("no '# %s: ...' line" % missing[0])
    reader = csv.DictReader(lines)
    if reader.fieldnames is None or list(reader.fieldnames) != list(COLUMNS):
        raise StudyError("the header is not %s" % ",".join(COLUMNS))
    settings: List[Setting] = []
    outcomes: List[List[Outcome]] = []
    for line, row in enumerate(reader, start=2):
        try:
            index = int(row["setting"])
            setting = Setting(float(row["timestep"]), row["integrator"], float(row["armature"]), row["role"])
            outcome = Outcome(row["robot"], row["origin"], float(row["fitness"]), float(row["distance"]),
                              row["stable"] == "1", float(row["seconds"]), row["problem"] or "")
        except (TypeError, ValueError) as e:
            raise StudyError("row %d: %s" % (line, e)) from None
        if setting.role not in ROLES:
            raise StudyError("row %d: unknown role %r" % (line, setting.role))
        if index == len(settings):
            settings.append(setting)
            outcomes.append([])
        elif index != len(settings) - 1 or settings[index] != setting:
            raise StudyError("row %d: setting %d is out of order or changes within its rows" % (line, index))
        outcomes[index].append(outcome)
    if not settings:
        raise StudyError("no rows")
    robots = [o.robot for o in outcomes[0]]
    for s, rows in enumerate(outcomes):
        if [o.robot for o in rows] != robots:
            raise StudyError("setting %d (%s) has other robots than setting 0" % (s, settings[s].label()))
    study = Study(meta, settings, outcomes)
    if study.index("reference") != 0:
        raise StudyError("the reference is not the first setting")
    study.index("noise")
    return study


def median(values: Sequence[float]) -> float:
    return float(np.median(values)) if len(values) > 0 else math.nan


def spearman(a: Sequence[float], b: Sequence[float]) -> float:
    """Spearman's rank correlation; NaN for fewer than two pairs or a constant side."""
    if len(a) != len(b) or len(a) < 2 or len(set(a)) == 1 or len(set(b)) == 1:
        return math.nan
    rho, _ = stats.spearmanr(a, b)
    return float(rho)


@dataclass
class Row:
    setting: Setting
    cost: float = 0.0
    flown_off: int = 0
    speedup: float = 0.0
    rho: float = math.nan
    median_diff: float = math.nan
    max_diff: float = math.nan
    unstable: int = 0
    compared: int = 0
    passed: bool = False


def compare(setting: Setting, outcomes: Sequence[Outcome], ref: Sequence[Outcome]) -> Row:
    """One setting against a reference over the robots stable in both. The cost is the median over
    the stable evaluations (an unstable one stops early), over all when none is stable."""
    row = Row(setting)
    seconds, a, b = [], [], []
    for o, r in zip(outcomes, ref):
        if not o.stable:
            row.unstable += 1
            continue
        seconds.append(o.seconds)
        row.flown_off += 1 if o.distance > FLOWN_OFF else 0
        if r.stable:
            a.append(r.fitness)
            b.append(o.fitness)
    diffs = np.abs(np.asarray(b, dtype=float) - np.asarray(a, dtype=float))
    row.compared = len(diffs)
    row.cost = median(seconds if seconds else [o.seconds for o in outcomes])
    row.rho = spearman(a, b)
    row.median_diff = median(diffs)
    row.max_diff = float(diffs.max()) if len(diffs) > 0 else math.nan
    return row


def ratio(a: float, b: float) -> float:
    with np.errstate(divide="ignore", invalid="ignore"):
        return float(np.float64(a) / np.float64(b))


@dataclass
class Report:
    comparable: int
    moving: int
    noise_floor: float
    threshold: float
    rows: List[Row]
    armature_tables: List[tuple] = field(default_factory=list)  # (its reference, its rows)
    choice: Optional[Row] = None


def evaluate(study: Study, warn: TextIO = sys.stderr) -> Report:
    ref = study.outcomes[study.index("reference")]
    noise = study.outcomes[study.index("noise")]
    moving_distance = float(study.meta["moving_distance"])
    for r in ref:
        if not r.stable:
            print("timestep_study: the reference is unstable for %s: %s" % (r.robot, r.problem), file=warn)
    comparable = [r for r in ref if r.stable]
    moving = sum(1 for r in comparable if r.distance > moving_distance)
    noise_floor = median([abs(n.fitness - r.fitness) for n, r in zip(noise, ref) if r.stable and n.stable])
    # min() keeps its first argument when the comparison fails: NaN without a noise measurement.
    threshold = min(NOISE_FACTOR * noise_floor, MAX_MEDIAN_DIFFERENCE)

    rows = []
    for setting, outcomes in zip(study.settings, study.outcomes):
        row = compare(setting, outcomes, ref)
        row.passed = row.rho >= MIN_SPEARMAN and row.median_diff <= threshold and row.unstable == 0
        rows.append(row)
    reference_cost = rows[0].cost
    for row in rows:
        row.speedup = ratio(reference_cost, row.cost)

    report = Report(len(comparable), moving, noise_floor, threshold, rows)
    for a, base in enumerate(study.settings):
        if base.role != "armature_reference":
            continue
        table = []
        for setting, outcomes in zip(study.settings, study.outcomes):
            if setting.armature == base.armature:
                row = compare(setting, outcomes, study.outcomes[a])
                row.speedup = ratio(reference_cost, row.cost)
                table.append(row)
        report.armature_tables.append((base, table))

    for row in rows:
        if row.passed and (report.choice is None or row.cost < report.choice.cost):
            report.choice = row
    return report


def table(rows: Sequence[Row], with_pass: bool) -> List[str]:
    lines = ["| setting | cost per evaluation (s) | speed-up | Spearman | median abs dF | max abs dF | unstable "
             "| > %s m |%s" % (number(FLOWN_OFF), " pass |" if with_pass else ""),
             "|---|---:|---:|---:|---:|---:|---:|---:|%s" % ("---|" if with_pass else "")]
    for row in rows:
        lines.append("| %s | %s | %s | %s | %s | %s | %d | %d |%s"
                     % (row.setting.label(), fixed(row.cost, 3), fixed(row.speedup, 2), fixed(row.rho, 4),
                        fixed(row.median_diff, 4), fixed(row.max_diff, 4), row.unstable, row.flown_off,
                        (" yes |" if row.passed else " no |") if with_pass else ""))
    return lines


def choice_line(choice: Optional[Row]) -> str:
    if choice is None:
        return "choice: none (not even the reference passed)"
    s = choice.setting
    return "choice: timestep %s integrator %s armature %s" % (number(s.timestep), s.integrator, number(s.armature))


def format_report(study: Study, report: Report) -> str:
    meta = study.meta
    robots = study.outcomes[0]
    from_files = sum(1 for o in robots if o.origin == "file")
    screening = Setting(float(meta["screen_timestep"]), meta["screen_integrator"], 0.0, "candidate")
    reference = study.settings[study.index("reference")]
    noise = study.settings[study.index("noise")]
    moving_distance = number(float(meta["moving_distance"]))
    left_out = " (robots with an unstable reference left out)" if report.comparable < len(robots) else ""
    lines = [
        "# Physics timestep study",
        "",
        "- robots: %d (%d example robot files, %d random bodies with N(0, 1) CPG brains, seed %s; %s random "
        "bodies screened at %s, up to %s brains each, keeping those that end > %s m from the start)"
        % (len(robots), from_files, len(robots) - from_files, meta["seed"], meta["bodies_screened"],
           screening.label(), meta["brains_per_body"], moving_distance),
        "- task: %s s per evaluation, config %s" % (number(float(meta["duration"])), meta["config"]),
        "- moving > %s m in the reference: %d of %d%s" % (moving_distance, report.moving, report.comparable, left_out),
        "- reference: %s; noise floor, median |F(%s) - F(reference)|: %s"
        % (reference.label(), noise.label(), fixed(report.noise_floor, 5)),
        "- pass: Spearman >= %s, median |dF| <= min(%s x noise floor, %s) = %s, no unstable robot"
        % (number(MIN_SPEARMAN), number(NOISE_FACTOR), number(MAX_MEDIAN_DIFFERENCE), fixed(report.threshold, 5)),
        "- cost: median wall time of one single-threaded evaluation (stable ones), %s evaluations in parallel; "
        "speed-up = reference cost / cost" % meta["threads"],
        "- unstable: MuJoCo warning or NaN; \"> %s m\": stable by that test but the core ended farther than %s m "
        "away, a numerical blow-up (not a pass criterion)" % (number(FLOWN_OFF), number(FLOWN_OFF)),
        "",
    ]
    lines += table(report.rows, True)
    for base, rows in report.armature_tables:
        lines += ["", "For information, the armature settings against %s as their reference (speed-up still "
                  "against %s):" % (base.label(), reference.label()), ""]
        lines += table(rows, False)
    lines += ["", choice_line(report.choice)]
    return "\n".join(lines) + "\n"


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(description="The timestep study's tables and choice from its CSV "
                                     "(scipy.stats.spearmanr, numpy.median)")
    parser.add_argument("csv", help="the CSV written by timestep_study --csv")
    args = parser.parse_args(argv)
    try:
        with open(args.csv, newline="") as f:
            study = read_study(f)
    except (OSError, StudyError) as e:
        print("timestep_study_report.py: %s: %s" % (args.csv, e), file=sys.stderr)
        return 2
    report = evaluate(study)
    sys.stdout.write(format_report(study, report))
    return 0 if report.choice is not None else 1


if __name__ == "__main__":
    sys.exit(main())
