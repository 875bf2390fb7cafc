"""Run summaries: one small JSON file per finished run that outlives its bag.

A study spans sessions and machines, and bags stay behind; a summary keeps what the findings
need. It holds the run's identity (mode, seed, the configuration as recorded and its digest, the
commit that ran it, the bag's checksum), its cost (evaluations, wall time) and the run reduced to
what the report's statistics read: every individual without its trajectory and brain weights
(fitness before and after learning, its learning curve, the inheritance twin, traits, tree
distance, the body), and every generation record. `summary_to_run` turns it back into the Run the report reads from a
bag, so the findings from summaries are those from the bags, number for number. Beside them, for
a reader, `values`: the run's own value of each finding (derived from the rest; the report
computes them again).

Floats are written with Python's repr (the shortest text that reads back the same double), so
nothing is rounded on the way.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import subprocess
from pathlib import Path
from typing import Any, Iterable, Iterator, Optional

import numpy as np
import yaml

from .runs import GenerationRecord, ReportError, Robot, Run

SUMMARY_FORMAT = 1
# Fields that differ between two runs of one seed: when and how fast it ran, not what it found.
TIMING_FIELDS = ("started", "wall_seconds", "bag", "commit", "cpu")
GENERATION_TIMING_FIELDS = ("wall_seconds",)


def cpu_use(times: str, launch_seconds: float, cores: int) -> dict:
    """The CPU use of a run from bash's `times` line of its processes ("3m2.5s 0m4.1s": user and
    system): its CPU seconds, and their share of the launch's wall time times the cores."""
    seconds = 0.0
    for part in times.split():
        match = re.fullmatch(r"(\d+)m([\d.]+)s", part)
        if not match:
            raise ReportError(f"not a time as bash's `times` prints it: {part!r}")
        seconds += 60 * int(match.group(1)) + float(match.group(2))
    return {"cpu_seconds": seconds, "launch_seconds": launch_seconds, "cores": cores,
            "share": seconds / (launch_seconds * cores) if launch_seconds > 0 and cores > 0 else math.nan}


def file_digest(path: str | Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def text_digest(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def repository_commit(directory: str | Path) -> str:
    """The commit checked out at `directory`, with "-dirty" when tracked files differ from it;
    "unknown" outside a git checkout."""
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=directory, capture_output=True, text=True,
                                check=True, timeout=30).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=directory,
                               capture_output=True, text=True, check=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return commit + ("-dirty" if dirty else "")


# --------------------------------------------------------------------------------------------
# Run -> summary -> Run

def robot_entry(robot: Robot) -> dict:
    return {"id": robot.id, "generation": robot.generation, "parents": list(robot.parent_ids),
            "fitness_before": robot.fitness_before, "fitness_after": robot.fitness_after,
            "was_learned": robot.was_learned, "evaluations": robot.evaluations,
            "traits": list(robot.traits) if robot.traits is not None else None,
            "tree_distance": robot.tree_distance, "written_back": robot.written_back,
            "fitness_twin": robot.fitness_twin, "inheritance_gain": robot.inheritance_gain,
            "learning_curve": list(robot.learning_curve), "body": [list(m) for m in robot.body]}


def robot_of(entry: dict) -> Robot:
    return Robot(id=int(entry["id"]), generation=int(entry["generation"]), parent_ids=tuple(entry["parents"]),
                 fitness_before=float(entry["fitness_before"]), fitness_after=float(entry["fitness_after"]),
                 was_learned=bool(entry["was_learned"]), evaluations=int(entry["evaluations"]),
                 path=np.empty((0, 2)),
                 traits=tuple(entry["traits"]) if entry["traits"] is not None else None,
                 tree_distance=entry["tree_distance"],
                 body=tuple(tuple(m) for m in entry["body"]),
                 written_back=float(entry["written_back"]),
                 learning_curve=tuple(entry["learning_curve"]),
                 fitness_twin=entry["fitness_twin"], inheritance_gain=entry["inheritance_gain"])


def generation_entry(g: GenerationRecord) -> dict:
    return {"index": g.index, "population": list(g.population), "offspring": list(g.offspring),
            "best_fitness": g.best_fitness, "mean_fitness": g.mean_fitness, "evaluations": g.evaluations,
            "wall_seconds": g.wall_seconds, "diversity": g.diversity, "environment": g.environment,
            "survivors_reevaluated": g.survivors_reevaluated,
            "reevaluated": [[i, f] for i, f in sorted(g.reevaluated.items())]}


def generation_of(entry: dict) -> GenerationRecord:
    return GenerationRecord(index=int(entry["index"]), population=tuple(entry["population"]),
                            offspring=tuple(entry["offspring"]), best_fitness=float(entry["best_fitness"]),
                            mean_fitness=float(entry["mean_fitness"]), evaluations=int(entry["evaluations"]),
                            wall_seconds=float(entry["wall_seconds"]), diversity=float(entry["diversity"]),
                            environment=int(entry["environment"]),
                            survivors_reevaluated=bool(entry["survivors_reevaluated"]),
                            reevaluated={int(i): float(f) for i, f in entry["reevaluated"]})


def run_values(run: Run) -> dict:
    """The run's one value of each finding and of the bodies-at-birth table, for a reader."""
    from . import endpoints
    from .inheritance import inheritance_of_run
    from .morphology import TRAITS
    from .runs import Notes
    from .stats import final_best, final_mean

    final = run.final
    values = {
        "final_mean_fitness": final_mean(run, final) if final else math.nan,
        "final_best_fitness": final_best(run, final) if final else math.nan,
        "best_fitness_by_generation": [float(v) for v in endpoints.best_series(run)],
        "newborn_fitness_before": endpoints.newborn_before(run),
        "learning_delta": endpoints.learning_delta(run),
        "inheritance_gain": endpoints.inheritance_gain(run),
        "inheritance_gain_by_generation": [endpoints.gain_in_generation(run, g.index) for g in run.generations],
        "diversity_change": endpoints.diversity_change(run),
        "tree_distance_fitness_correlation": endpoints.distance_fitness_correlation(run),
    }
    values.update({f"final_trait_{name}": endpoints.final_trait(k)(run) for k, name in enumerate(TRAITS)})
    at_birth = inheritance_of_run(run, Notes())
    values.update({"same_body_as_brain_parent": at_birth["share"],
                   "tree_distance_to_brain_parent": at_birth["distance"],
                   "inheritance_gain_same_body": at_birth["gain_same"],
                   "inheritance_gain_other_body": at_birth["gain_other"]})
    return values


def run_summary(run: Run, config_yaml: str, bag: Optional[str | Path], commit: str) -> dict:
    """The summary of a run read from its bag (before its system is named)."""
    final = run.final
    bag_entry = None
    if bag is not None:
        bag_entry = {"name": Path(bag).name, "sha256": file_digest(bag), "bytes": Path(bag).stat().st_size}
    return {
        "format": SUMMARY_FORMAT,
        "mode": run.mode,
        "seed": run.seed,
        "started": run.started,
        "config_digest": text_digest(config_yaml),
        "config": run.config,
        "commit": commit,
        "bag": bag_entry,
        "generations_completed": len(run.generations),
        "evaluations": final.evaluations if final else 0,
        "wall_seconds": final.wall_seconds if final else 0.0,
        "values": run_values(run),
        "robots": [robot_entry(run.robots[i]) for i in sorted(run.robots)],
        "generation_records": [generation_entry(g) for g in run.generations],
    }


def summary_to_run(doc: dict, source: str | Path) -> Run:
    """The Run a summary describes; ReportError when it is not one."""
    try:
        if doc.get("format") != SUMMARY_FORMAT:
            raise ReportError(f"{source}: not a run summary of format {SUMMARY_FORMAT} "
                              f"(format {doc.get('format')!r})")
        robots = {r.id: r for r in (robot_of(e) for e in doc["robots"])}
        generations = [generation_of(e) for e in doc["generation_records"]]
        return Run(bag=str(source), mode=str(doc["mode"]), seed=int(doc["seed"]), started=str(doc["started"]),
                   config=doc["config"] or {}, robots=robots, generations=generations)
    except (KeyError, TypeError, ValueError) as error:
        raise ReportError(f"{source}: a malformed run summary ({type(error).__name__}: {error})") from error


# --------------------------------------------------------------------------------------------
# Files

def dumps(doc: dict) -> str:
    """The summary as text: one key per line, and one individual or generation per line, so that
    a diff of two summaries shows what changed."""
    lines = ["{"]
    items = list(doc.items())
    for k, (key, value) in enumerate(items):
        comma = "," if k < len(items) - 1 else ""
        if isinstance(value, list) and value and isinstance(value[0], dict):
            lines.append(f"  {json.dumps(key)}: [")
            for j, entry in enumerate(value):
                lines.append("    " + json.dumps(entry, separators=(",", ":")) + ("," if j < len(value) - 1 else ""))
            lines.append("  ]" + comma)
        else:
            lines.append(f"  {json.dumps(key)}: {json.dumps(value, separators=(',', ':'))}{comma}")
    lines.append("}")
    return "\n".join(lines) + "\n"


def summarise_bag(bag: str | Path, commit: str) -> dict:
    """Read a bag and summarise its run; ReportError when the bag cannot be read."""
    from .runs import Notes, read_run
    import rosbag  # here, so that reading summaries needs no ROS

    notes = Notes()
    run = read_run(bag, notes)
    with rosbag.Bag(str(bag)) as reader:
        info = next((m for _, m, _ in reader.read_messages(topics=["/lamarck/run_info"])), None)
    return run_summary(run, info.config_yaml if info is not None else "", bag, commit)


def write_summary(doc: dict, path: str | Path) -> None:
    """Writes atomically: a summary on disk is always whole."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(dumps(doc))
    tmp.replace(path)


def read_summary(path: str | Path) -> dict:
    try:
        return json.loads(Path(path).read_text())
    except OSError as error:
        raise ReportError(f"cannot read run summary {path}: {error.strerror or error}") from error
    except json.JSONDecodeError as error:
        raise ReportError(f"{path}: not a run summary (not JSON: {error})") from error


def summary_files(sources: Iterable[str | Path]) -> list[Path]:
    """The summaries named: files as given, directories for their *.json files (sorted)."""
    files = []
    for source in sources:
        source = Path(source)
        if source.is_dir():
            files += sorted(p for p in source.glob("*.json") if p.is_file())
        elif source.is_file():
            files.append(source)
        else:
            raise ReportError(f"no run summary or directory of summaries at {source}")
    if not files:
        raise ReportError("no run summaries in " + ", ".join(str(s) for s in sources))
    return files


def read_runs(sources: Iterable[str | Path]) -> list[Run]:
    return [summary_to_run(read_summary(p), p) for p in summary_files(sources)]


def comparable(doc: dict) -> dict:
    """A summary without its timing fields: two runs of one seed give equal ones."""
    kept = {k: v for k, v in doc.items() if k not in TIMING_FIELDS}
    kept["generation_records"] = [{k: v for k, v in g.items() if k not in GENERATION_TIMING_FIELDS}
                                  for g in doc.get("generation_records", [])]
    return kept


def differences(a: Any, b: Any, path: str = "") -> Iterator[tuple[str, Any, Any]]:
    """Every place where a and b (summaries, or parts of them) differ, as (path, a's value,
    b's value), the path in the summary's own keys and list indices (robots[3].fitness_after).
    Values are compared exactly (NaN as NaN): a run made again from its seed repeats every bit."""
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            where = f"{path}.{key}" if path else str(key)
            if key not in a or key not in b:
                yield where, a.get(key, "(absent)"), b.get(key, "(absent)")
            else:
                yield from differences(a[key], b[key], where)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            yield f"{path} (length)", len(a), len(b)
        for i, (x, y) in enumerate(zip(a, b)):
            yield from differences(x, y, f"{path}[{i}]")
    elif type(a) is not type(b) or (a != b and not both_nan(a, b)):
        yield path, a, b


def both_nan(a: Any, b: Any) -> bool:
    """NaN (a statistic without data, e.g. a correlation of one newborn) repeats as NaN."""
    return isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b)


def value_count(tree: Any) -> int:
    """How many values differences() compares in tree: its leaves, in maps and lists alike."""
    if isinstance(tree, dict):
        return sum(value_count(v) for v in tree.values())
    if isinstance(tree, list):
        return sum(value_count(v) for v in tree)
    return 1


def summary_differences(first: dict, second: dict) -> list[tuple[str, Any, Any]]:
    """Where two summaries of one run disagree, timings aside (comparable)."""
    return list(differences(comparable(first), comparable(second)))


# --------------------------------------------------------------------------------------------
# Is a recorded run the one a study asks for?

def leaves(tree: dict, prefix: tuple = ()):
    for key, value in tree.items():
        if isinstance(value, dict):
            yield from leaves(value, prefix + (key,))
        else:
            yield prefix + (key,), value


def same_value(a: Any, b: Any) -> bool:
    """Whether recorded value a is wanted value b. A wanted map (an entry of a list of sections,
    e.g. evolution.environments) names only some keys: the recorded one has every key."""
    if isinstance(a, dict) and isinstance(b, dict):
        return all(key in a and same_value(a[key], value) for key, value in b.items())
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-15)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same_value(x, y) for x, y in zip(a, b))
    return a == b


def config_difference(recorded: dict, wanted: dict) -> Optional[str]:
    """None when a run recorded with `recorded` is a run of `wanted`; else the first key that
    differs, as a phrase."""
    for path, value in leaves(wanted):
        node = recorded
        for key in path:
            node = node.get(key) if isinstance(node, dict) else None
        if node is not None and not same_value(node, value):
            return f"recorded with {'.'.join(path)} = {node!r}, not {value!r}"
    return None


def summary_state(path: str | Path, mode: str, seed: int, wanted: dict) -> str:
    """"finished" when `path` summarises a finished run of this mode, seed and configuration,
    "missing" when there is no file, or "foreign WHY"."""
    path = Path(path)
    if not path.exists():
        return "missing"
    try:
        doc = read_summary(path)
        run = summary_to_run(doc, path)
    except ReportError as error:
        return f"foreign {error}"
    if doc["mode"] != mode or int(doc["seed"]) != seed:
        return f"foreign a run of mode {doc['mode']}, seed {doc['seed']}"
    difference = config_difference(run.config, wanted)
    if difference:
        return "foreign " + difference
    generations = int((run.config.get("evolution") or {}).get("generations", 0))
    if not generations or len(run.generations) < generations:
        return f"foreign an unfinished run ({len(run.generations)} of {generations} generations)"
    return "finished"


def wanted_config(plan_json: str | Path) -> dict:
    """The configuration a study asks for, from plan_study's JSON (ReportError when it is not one)."""
    text = Path(plan_json).read_text()
    try:
        return json.loads(text)["config"]
    except (ValueError, KeyError, TypeError):
        raise ReportError(f"{plan_json}: not the JSON of plan_study --json (no configuration in it)") from None


def bag_state(bag: str | Path, mode: str, seed: int, wanted: dict) -> str:
    """"finished", "missing", "partial K G" or "foreign WHY" (a bag of another run or
    configuration, or unreadable). Finished: the generations the bag's own configuration asks
    for are all recorded, and the bag is this run's."""
    try:
        import rosbag
        with rosbag.Bag(str(bag)) as reader:
            info = next((m for _, m, _ in reader.read_messages(topics=["/lamarck/run_info"])), None)
            done = {m.index for _, m, _ in reader.read_messages(topics=["/lamarck/generations"])}
    except FileNotFoundError:
        return "missing"
    except Exception as error:  # rosbag raises many types for a damaged or unindexed bag
        return f"foreign unreadable ({type(error).__name__}: {error})"
    if info is None:
        return "foreign no run information"
    if info.mode != mode or int(info.seed) != seed:
        return f"foreign a run of mode {info.mode}, seed {info.seed}"
    recorded = yaml.safe_load(info.config_yaml) or {}
    difference = config_difference(recorded, wanted)
    if difference:
        return "foreign " + difference
    generations = int(recorded.get("evolution", {}).get("generations", 0))
    return "finished" if generations and len(done) >= generations else f"partial {len(done)} {generations}"
