"""The report command: read the bags, draw the figures, write summary.json and the pages."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Callable, Optional, Sequence

from . import best_robots as report_best
from . import findings as paper_findings
from . import morphology as report_morphology
from . import pictures, video
from .figures import (Figure, task_settings, plot_fitness, plot_learning_delta, plot_newborn_before,
                      plot_parents_offspring, plot_trajectories)
from .gain_figure import plot_inheritance_gain
from .overview import controls_note
from .page import (TABLE_HEADER, finding_rows, findings, json_clean, markdown_table, table_rows, write_html,
                   write_markdown)
from .plotting import plt
from .runs import Notes, ReportError, name_systems, read_run
from .summaries import read_runs as read_summaries
from .scale import fitness_scale
from .stats import CONFIDENCE, efficiency, group_systems, system_summary


# --------------------------------------------------------------------------------------------
# Command

def draw_figure(name: str, notes: Notes, plot: Callable[..., Optional[Figure]], *args) -> Optional[Figure]:
    """One figure; a figure that fails or has no data is noted and skipped, so that the
    others and the tables still come out."""
    try:
        figure = plot(*args)
    except Exception as error:  # a plotting bug must not cost the whole report
        plt.close("all")
        notes.add(f"figure '{name}' failed: {type(error).__name__}: {error}")
        return None
    if figure is None:
        notes.add(f"figure '{name}' skipped: the bags hold no data for it")
    return figure


def run_scale(runs: list, notes: Notes) -> Optional[dict]:
    """The fitness scale of the runs' task; noted when the runs' tasks give different scales."""
    scales = [fitness_scale(task_settings(run.config)) for run in runs]
    if any(scale != scales[0] for scale in scales[1:]):
        notes.add("the runs were recorded with different task settings: the fitness scale is that of the first bag")
    return scales[0] if scales else None


def make_report(bags: Sequence[str | Path], out: Path, make_video: bool = False, robot_pictures: bool = True,
                from_summaries: bool = False) -> dict:
    """Read the bags, write figures and pages into `out`, return the summary dict. With
    `make_video`, also an MP4 of the best robot of each system; `robot_pictures` renders the best
    robots (MuJoCo, offscreen). With `from_summaries`, `bags` are run summaries or directories of
    them (summaries.py): everything but what needs the recorded paths and motions (trajectories,
    pictures, videos)."""
    notes = Notes()
    runs = read_summaries(bags) if from_summaries else [read_run(Path(bag), notes) for bag in bags]
    if from_summaries:
        make_video = robot_pictures = False
    name_systems(runs)
    for run in runs:
        report_morphology.fill_missing(run, notes)
    out.mkdir(parents=True, exist_ok=True)
    systems = group_systems(runs)
    # The findings first: the figures cite their rows (run-level tests, one family), and make none.
    found = paper_findings.findings_summary(systems, notes)
    rows = {r["id"]: r for r in found["rows"]}
    eff = efficiency(systems)
    figures = [draw_figure("fitness", notes, plot_fitness, systems, out, eff),
               draw_figure("newborn fitness before learning", notes, plot_newborn_before,
                           systems, out, rows),
               draw_figure("parents vs offspring", notes, plot_parents_offspring, systems, out),
               draw_figure("learning delta", notes, plot_learning_delta, systems, out),
               draw_figure("inheritance gain", notes, plot_inheritance_gain, systems, out, rows)]
    if not from_summaries:
        figures.append(draw_figure("trajectories", notes, plot_trajectories, systems, out, notes))
    morphology = report_morphology.morphology_summary(systems)
    for name, recorded in morphology["recorded"].items():
        if not recorded:
            notes.add(f"the {name} bags hold no morphology and it could not be computed: its "
                      "morphology figures are left out")
    figures += [draw_figure("traits", notes, report_morphology.plot_traits, systems, out, rows),
                draw_figure("tree distance vs fitness", notes, report_morphology.plot_distance_vs_fitness,
                            systems, out, morphology["distance_vs_fitness"], rows),
                draw_figure("tree distance over generations", notes,
                            report_morphology.plot_distance_over_generations, systems, out),
                draw_figure("diversity", notes, report_morphology.plot_diversity, systems, out),
                draw_figure("PCA of the traits", notes, report_morphology.plot_pca, systems, out)]
    if robot_pictures:
        figures.append(draw_figure("best robots", notes, pictures.plot_best_robots, systems, out, notes))
    videos = video.write_video(systems, out, notes) if make_video else []
    summary = {
        "bags": [str(b) for b in bags],
        "fitness_scale": run_scale(runs, notes),
        "systems": {s.name: system_summary(s) for s in systems},
        "confidence": CONFIDENCE,
        "efficiency": eff,
        "learning_delta": paper_findings.learning_delta_summary(systems, found),
        "morphology": morphology,
        "findings": found,
        "figures": [vars(f) for f in figures if f is not None],
        "videos": videos,
        "best_robots": report_best.best_robots(systems),
        "warnings": notes.items,
    }
    summary = json_clean(summary)
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    write_markdown(summary, out)
    write_html(summary, out)
    return summary


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(
        description="Figures, summary table and statistics of evolution runs, from their bags.")
    parser.add_argument("bags", nargs="+", metavar="BAG",
                        help="one bag per run (with --summaries: run summaries or directories of them)")
    parser.add_argument("--summaries", action="store_true",
                        help="the inputs are run summaries (run_summary write), not bags: the findings, "
                             "tables and figures of fitness, learning and morphology, without trajectories, "
                             "pictures or videos")
    parser.add_argument("--out", required=True, type=Path, help="directory to write into")
    parser.add_argument("--video", action="store_true",
                        help="also write best_<system>.mp4: the best robot of each system walking its "
                             "recorded path (needs ffmpeg; about 2 minutes per system on two cores)")
    parser.add_argument("--no-pictures", action="store_true",
                        help="do not render the best robots (MuJoCo, offscreen, under xvfb-run without a display)")
    args = parser.parse_args(argv)
    try:
        summary = make_report(args.bags, args.out, make_video=args.video, robot_pictures=not args.no_pictures,
                              from_summaries=args.summaries)
    except ReportError as error:
        print(f"report.py: error: {error}", file=sys.stderr)
        return 2
    except OSError as error:  # the output directory or a file in it cannot be written
        print(f"report.py: error: cannot write {error.filename or args.out}: {error.strerror or error}",
              file=sys.stderr)
        return 2
    print(markdown_table(TABLE_HEADER, table_rows(summary)))
    for line in findings(summary):
        print(line)
    print()
    print(markdown_table(paper_findings.FINDINGS_HEADER, finding_rows(summary)))
    if controls_note(summary):
        print(controls_note(summary))
    print(f"\nwrote {args.out / 'index.html'}")
    return 0
