"""The report's pages: the tables, the findings and the method text, written as summary.md
and index.html."""

from __future__ import annotations

import html
import math
from pathlib import Path
from typing import Any, Optional, Sequence

from . import best_robots as report_best
from . import findings as paper_findings
from . import overview
from .stats import COMPARED

MISSING = "–"


# --------------------------------------------------------------------------------------------
# Tables and pages

def json_clean(value: Any) -> Any:
    """Replace NaN and infinities (not JSON) by null, recursively."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: json_clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_clean(v) for v in value]
    return value


def fmt(value: Optional[float], spec: str = ".4g") -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return MISSING
    return format(value, spec)


def span(values: Sequence[int]) -> str:
    if not values:
        return "0"
    low, high = min(values), max(values)
    return str(low) if low == high else f"{low}-{high}"


TABLE_HEADER = ("system", "runs", "generations/run", "individuals (all runs)", "final best",
                "final mean", "evaluations/run", "wall s/run", "evaluations/s")


def table_rows(summary: dict) -> list[tuple[str, ...]]:
    rows = []
    for name, s in summary["systems"].items():
        rows.append((name, str(s["runs"]), span(s["generations_per_run"]),
                     str(s["individuals_total"]),
                     pm(s["final_best_fitness"], s["final_best_fitness_ci"]),
                     pm(s["final_mean_fitness"], s["final_mean_fitness_ci"]),
                     fmt(s["evaluations"], ",.0f"), fmt(s["wall_seconds"], ",.1f"),
                     fmt(s["evaluations_per_second"], ",.1f")))
    return rows


def pm(mean: Optional[float], half: Optional[float]) -> str:
    text = fmt(mean)
    return text if half is None or not math.isfinite(half) else f"{text} ± {fmt(half, '.2g')}"


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def findings(summary: dict) -> list[str]:
    """Sentences for the paper's headline numbers, computed from the data, each with the verdict of
    its findings row (the tests are those of the table, over runs)."""
    lines = []
    systems = summary["systems"]
    rows = {r["id"]: r for r in (summary.get("findings") or {}).get("rows", [])}

    def verdict(key: str) -> str:
        r = rows.get(key)
        return f" (finding ({r['finding']}): {paper_findings.verdict_text(r)})" if r else ""

    if all(n in systems for n in COMPARED):
        a, b = (systems[n]["final_mean_fitness"] for n in COMPARED)
        if a is not None and b is not None and b != 0:
            lines.append(f"Final mean fitness of {COMPARED[0]} is {(a - b) / abs(b) * 100:+.1f}% "
                         f"relative to {COMPARED[1]} ({a:.4g} vs {b:.4g}){verdict('final_mean_fitness')}.")
    eff = summary["efficiency"]
    if eff:
        gen = eff["lamarckian_generation_reaching_it"]
        if gen is None:
            lines.append(f"The Lamarckian mean max fitness never reaches the Darwinian final "
                         f"one ({eff['darwinian_final_mean_max_fitness']:.4g}){verdict('efficiency')}.")
        else:
            # Both systems measured the same way: the first generation whose mean max reaches
            # the Darwinian final value, and the evaluations spent by then.
            lines.append(
                f"The mean max fitness reaches the Darwinian final value "
                f"({eff['darwinian_final_mean_max_fitness']:.4g}) at generation {gen} in the Lamarckian "
                f"runs, after {eff['lamarckian_evaluations_by_then']:,.0f} evaluations per run, and at "
                f"generation {eff['darwinian_generation_reaching_it']} in the Darwinian runs, after "
                f"{eff['darwinian_evaluations_by_then']:,.0f}{verdict('efficiency')}.")
    for name, percent in summary["learning_delta"]["percent_above_own_control"].items():
        if percent is not None and math.isfinite(percent):
            control = summary["learning_delta"]["control_of"][name]
            key = paper_findings.CONTROL_ROWS[name][0]
            direction = "higher" if percent >= 0 else "lower"
            lines.append(f"Mean learning delta of {name} (mean over runs) is {abs(percent):.0f}% {direction} than "
                         f"that of its fixed-body control ({control}){verdict(key)}.")
    return lines


BEST_ROBOTS_NOTE = ("The fittest members of each system's last generations (all runs pooled), with the bag "
                    "of their run (its full path is in the list of bags at the top).")
REPLAY_COMMAND = "roslaunch lamarck_evolution replay.launch bag:=BAG id:=ID"
EXPORT_COMMAND = "rosrun lamarck_evolution export_robot BAG ID --out ROBOT.yaml"


def best_robots_how(summary: dict) -> tuple[str, str, str]:
    """The sentence on replaying and exporting a best robot, as text with the commands apart:
    (before, the commands, the best robot's own replay command)."""
    best = summary["best_robots"][0]["replay"] if summary.get("best_robots") else ""
    return ("To replay one in rviz from its recorded motion, or to make it a robot file:", REPLAY_COMMAND + "; " +
            EXPORT_COMMAND, best)


def figure_id(figure: dict) -> str:
    """The page id of a figure (apart from the ids of the sections)."""
    return "figure-" + anchor(figure["file"])


def video_caption(v: dict) -> str:
    return (f"The best {v['system']} robot (id {v['robot']}, seed {v['seed']}, fitness {v['fitness']:.4g}) walking "
            f"{v['source']}, {v['seconds']:.1f} s of simulated time in {v['frames']} frames at {v['rate']:g} per "
            "second: left, MuJoCo's picture of each recorded state, the targets as blue posts with their "
            "tolerance zones; right, the core's path so far (the whole path in grey), the start (purple square) "
            "and the targets' tolerance boxes (blue, numbered in order); above, the simulated clock and the "
            "robot's recorded fitness.")


def write_markdown(summary: dict, out: Path) -> None:
    parts = ["# Evolution report", "", "## What this shows", ""]
    parts += [f"- {line}" for line in overview.what_this_shows(summary)]
    parts += ["", "Read from: " + ", ".join(f"`{b}`" for b in summary["bags"]),
              "", "## Systems", "", markdown_table(TABLE_HEADER, table_rows(summary)), "",
              "Final best / mean: of the last generation's population (fitness after learning), "
              "mean over runs (± the 95% CI where a system has two or more runs). Evaluations and wall "
              "seconds: of the last generation record, mean over runs; evaluations/s: their ratio, mean "
              "over runs.", ""]
    parts += [f"- {line}" for line in findings(summary)]
    if summary.get("findings"):
        parts += ["", "## The paper's findings, one by one", "",
                  markdown_table(paper_findings.FINDINGS_HEADER, finding_rows(summary)), "",
                  overview.controls_note(summary), "", paper_findings.method_text(summary), "",
                  "### Bodies at birth: the newborn and its brain parent", "",
                  markdown_table(paper_findings.INHERITANCE_HEADER, paper_findings.inheritance_rows(summary)), "",
                  paper_findings.INHERITANCE_NOTE]
    if summary.get("best_robots"):
        before, commands, best = best_robots_how(summary)
        parts += ["", "## Best robots", "", report_best.markdown(summary["best_robots"]), "",
                  BEST_ROBOTS_NOTE, "", f"{before} `{commands}`; the best: `{best}`."]
    parts += ["", "## Figures", ""]
    parts += [f"- `{f['file']}`: {f['caption']}" for f in summary["figures"]]
    if summary.get("videos"):
        parts += ["", "## Videos", ""]
        parts += [f"- `{v['file']}`: {video_caption(v)}" for v in summary["videos"]]
    if summary["warnings"]:
        parts += ["", "## Warnings", ""] + [f"- {w}" for w in summary["warnings"]]
    (out / "summary.md").write_text("\n".join(parts) + "\n")


def finding_rows(summary: dict) -> list[tuple[str, ...]]:
    return [paper_findings.finding_cells(r) for r in overview.shown_findings(summary)]


def html_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>"
                   for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def anchor(file_name: str) -> str:
    return file_name.rsplit(".", 1)[0]


def contents(summary: dict) -> str:
    """The page's contents list: its sections and every figure."""
    esc = html.escape
    items = ["<li><a href='#what-this-shows'>What this shows</a></li>", "<li><a href='#systems'>Systems</a></li>"]
    if summary.get("findings"):
        items.append("<li><a href='#findings'>The paper's findings, one by one</a></li>")
    if summary.get("best_robots"):
        items.append("<li><a href='#best'>Best robots</a></li>")
    items += [f"<li><a href='#{esc(figure_id(f))}'>{esc(f['title'])}</a></li>" for f in summary["figures"]]
    if summary.get("videos"):
        items.append("<li><a href='#videos'>Videos</a></li>")
    if summary["warnings"]:
        items.append("<li><a href='#warnings'>Warnings</a></li>")
    return "<nav><h2>Contents</h2><ol>" + "".join(items) + "</ol></nav>"


def bags_list(summary: dict) -> str:
    """Every bag once, with its system and seed."""
    esc = html.escape
    items = []
    for name, s in summary["systems"].items():
        for bag, seed in zip(s["bags"], s["seeds"]):
            items.append(f"<li>{esc(name)}, seed {seed}: <code>{esc(bag)}</code></li>")
    return "<h2 id='bags'>Bags</h2><ul>" + "".join(items) + "</ul>"


def figure_html(figure: dict) -> str:
    esc = html.escape
    runs = ",".join(f"{name}:{n}" for name, n in figure.get("runs", {}).items())
    return (f"<figure id='{esc(figure_id(figure))}' data-bands='{figure.get('bands', 0)}' data-runs='{esc(runs)}'>"
            f"<h3>{esc(figure['title'])}</h3><img src='{esc(figure['file'])}' alt='{esc(figure['title'])}'>"
            f"<figcaption>{esc(figure['caption'])}</figcaption></figure>")


STYLE = ("body{font-family:sans-serif;max-width:1300px;margin:auto}"
         "table{border-collapse:collapse}td,th{border:1px solid #999;padding:3px 8px}"
         "img{max-width:100%}video{max-width:100%}figure{margin:2em 0}"
         "nav{columns:2;font-size:90%}"
         "#what-this-shows{border:2px solid #444;background:#f4f4ee;padding:0.5em 1.5em;margin:1em 0}")


def write_html(summary: dict, out: Path) -> None:
    esc = html.escape
    parts = ["<!DOCTYPE html>", "<html lang='en'><head><meta charset='utf-8'><title>Evolution report</title>",
             f"<style>{STYLE}</style></head><body>",
             "<h1>Evolution report</h1>",
             "<section id='what-this-shows'><h2>What this shows</h2><ul>"
             + "".join(f"<li>{esc(line)}</li>" for line in overview.what_this_shows(summary)) + "</ul></section>",
             contents(summary),
             bags_list(summary),
             "<h2 id='systems'>Systems</h2>", html_table(TABLE_HEADER, table_rows(summary)),
             "<p>Final best / mean: of the last generation's population, mean over runs (± the 95% confidence "
             "interval where a system has two or more runs). Evaluations and wall seconds: of the last "
             "generation record, mean over runs.</p>"]
    if findings(summary):
        parts += ["<ul>"] + [f"<li>{esc(line)}</li>" for line in findings(summary)] + ["</ul>"]
    if summary.get("findings"):
        parts += ["<h2 id='findings'>The paper's findings, one by one</h2>",
                  html_table(paper_findings.FINDINGS_HEADER, finding_rows(summary))]
        if overview.controls_note(summary):
            parts.append(f"<p>{esc(overview.controls_note(summary))}</p>")
        parts += [f"<p>{esc(paper_findings.method_text(summary))}</p>",
                  "<h3 id='inheritance'>Bodies at birth: the newborn and its brain parent</h3>",
                  html_table(paper_findings.INHERITANCE_HEADER, paper_findings.inheritance_rows(summary)),
                  f"<p>{esc(paper_findings.INHERITANCE_NOTE)}</p>"]
    if summary.get("best_robots"):
        before, commands, best = best_robots_how(summary)
        parts += ["<h2 id='best'>Best robots</h2>", report_best.html_table(summary["best_robots"]),
                  f"<p>{esc(BEST_ROBOTS_NOTE)} {esc(before)} <code>{esc(commands)}</code>; the best: "
                  f"<code>{esc(best)}</code>.</p>"]
    parts.append("<h2 id='figures'>Figures</h2>")
    parts += [figure_html(figure) for figure in summary["figures"]]
    if summary.get("videos"):
        parts.append("<h2 id='videos'>Videos</h2>")
        for v in summary["videos"]:
            parts.append(f"<figure id='video-{esc(v['system'])}'><video controls src='{esc(v['file'])}'></video>"
                         f"<figcaption>{esc(video_caption(v))}</figcaption></figure>")
    if summary["warnings"]:
        parts += ["<h2 id='warnings'>Warnings</h2><ul>"] + [f"<li>{esc(w)}</li>" for w in summary["warnings"]]
        parts.append("</ul>")
    # After loading, the page marks every picture as loaded or not, and names the broken ones,
    # so that a reader (or a headless browser in the tests) sees a figure that did not load.
    parts.append("<script>window.addEventListener('load', function () {"
                 "var broken = [];"
                 "for (var i = 0; i < document.images.length; i++) {"
                 "var img = document.images[i];"
                 "var ok = img.complete && img.naturalWidth > 0;"
                 "img.setAttribute('data-loaded', ok ? 'yes' : 'no');"
                 "if (!ok) { broken.push(img.getAttribute('src')); } }"
                 "document.body.setAttribute('data-images-checked', String(document.images.length));"
                 "if (broken.length) { var p = document.createElement('p');"
                 "p.textContent = 'Figures that did not load: ' + broken.join(', ');"
                 "p.style.color = 'red'; document.body.insertBefore(p, document.body.firstChild); }"
                 "});</script>")
    parts.append("</body></html>")
    (out / "index.html").write_text("\n".join(parts) + "\n")
