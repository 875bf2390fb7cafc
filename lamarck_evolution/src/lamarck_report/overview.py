"""The report's box "What this shows": the runs behind the report, how much they can show, the
findings with their strength, and the fitness scale; and the findings table as the page shows
it (the rows on the fixed-body controls only when their runs are there)."""

from __future__ import annotations

from .findings import CONTROL_ROWS as CONTROL_ROWS_OF
from .findings import AS_IN_PAPER, NOT_RESOLVED, NOT_TESTED, OPPOSITE, fmt, number, verdict_text
from .scale import scale_text
from .stats import COMPARED

CONTROLS = ("fixed_body_lamarckian", "fixed_body_darwinian")
# The findings that compare evolving bodies with the fixed-body controls.
CONTROL_ROWS = ("learning_delta_lamarckian_vs_control", "learning_delta_darwinian_vs_control",
                "morphological_intelligence_amplified")


def has_controls(summary: dict) -> bool:
    return any(name in summary["systems"] for name in CONTROLS)


def shown_findings(summary: dict) -> list[dict]:
    """The findings rows the pages show: without the control rows when no control was run."""
    rows = (summary.get("findings") or {}).get("rows", [])
    if has_controls(summary):
        return rows
    return [r for r in rows if r["id"] not in CONTROL_ROWS]


def controls_note(summary: dict) -> str:
    """What the pages say instead of the control rows."""
    if has_controls(summary) or not summary.get("findings"):
        return ""
    return ("Finding (iv), whether evolving bodies learn more than the fixed initial bodies, needs the "
            "fixed-body control runs (" + " and ".join(CONTROLS) + "): these runs include none, so it is not "
            "tested.")


def runs_sentence(summary: dict) -> str:
    parts = []
    for name, s in summary["systems"].items():
        seeds = ", ".join(str(seed) for seed in s["seeds"])
        parts.append(f"{name}: {s['runs']} run{'s' if s['runs'] != 1 else ''} (seed{'s' if s['runs'] != 1 else ''} "
                     f"{seeds})")
    return "These runs: " + "; ".join(parts) + "."


def strength_sentence(summary: dict) -> str:
    counts = [s["runs"] for s in summary["systems"].values()]
    if not counts:
        return ""
    if max(counts) < 2:
        return ("One run per system shows nothing: with one run of each, a difference between the systems "
                "cannot be told from the spread between seeds, no test can be made, and no figure has a "
                "confidence band. The numbers below describe these runs only.")
    single = [name for name, s in summary["systems"].items() if s["runs"] < 2]
    if single:
        return (", ".join(single) + (" has" if len(single) == 1 else " have") + " one run only, which shows "
                "nothing about how it differs from the others; the tests below use the systems with two or "
                "more runs.")
    few = min(counts)
    return (f"At least {few} runs per system: the findings are tested over runs (one value per run), so "
            f"only effects large against the spread between seeds can be resolved at this scale.")


def finding_sentence(r: dict) -> str:
    low, high = r["effect_ci"]
    effect = f"{r['effect_name']} {fmt(r['effect'])} [{fmt(low)}, {fmt(high)}]" if number(r["effect"]) else ""
    p = f"p = {fmt(r.get('p_holm'))} after Holm ({r.get('family')})" if number(r.get("p_holm")) else ""
    strength = ", ".join(x for x in (p, effect) if x)
    return f"({r['finding']}) {r['title']}: {r['verdict']}" + (f" ({strength})" if strength else "") + "."


def findings_sentences(summary: dict) -> list[str]:
    rows = shown_findings(summary)
    if not rows:
        return []
    resolved = [r for r in rows if r["verdict"] in (AS_IN_PAPER, OPPOSITE)]
    unresolved = [r for r in rows if r["verdict"] == NOT_RESOLVED]
    untested = [r for r in rows if r["verdict"] == NOT_TESTED]
    lines = [finding_sentence(r) for r in resolved]
    if unresolved:
        seeds = [r["seeds_to_resolve"] for r in unresolved if r.get("seeds_to_resolve")]
        if resolved:
            text = f"{len(unresolved)} of the {len(rows)} findings checked are not resolved at this scale"
        elif len(unresolved) == len(rows):
            text = f"None of the {len(rows)} findings checked is resolved at this scale"
        else:
            text = f"None of the {len(rows)} findings checked is resolved at this scale ({len(unresolved)} tested)"
        if seeds:
            text += (f"; with effects as large as observed, resolving them would take from {min(seeds)} to "
                     f"{max(seeds)} runs per system")
        lines.append(text + " (the table below has each).")
    elif not resolved:
        lines.append(f"None of the {len(rows)} findings could be tested with these runs.")
    if untested:
        lines.append(f"{len(untested)} not tested: the bags lack a system or a measure they need.")
    return lines


def fitness_sentence(summary: dict) -> str:
    parts = []
    for name in [n for n in COMPARED if n in summary["systems"]] or list(summary["systems"]):
        s = summary["systems"][name]
        if not number(s["final_best_fitness"]):
            continue
        text = f"{name} {s['final_best_fitness']:.3f}"
        if number(s["final_best_fitness_ci"]):
            text += f" ± {s['final_best_fitness_ci']:.2g}"
        parts.append(text)
    if not parts:
        return ""
    scale = summary.get("fitness_scale")
    best = f" (both targets along the straight path would score {scale['all_targets_through_centres']:.3f})" \
        if scale and len(scale["targets"]) == 2 else ""
    return "Best fitness of the final population, mean over runs: " + ", ".join(parts) + best + "."


def learning_sentence(summary: dict) -> str:
    """Morphological intelligence, said only when the controls were run: the findings rows (iv),
    one value per run (generations after the first, learned newborns), with their verdicts."""
    if not has_controls(summary):
        return ""
    parts = []
    rows = {r["id"]: r for r in (summary.get("findings") or {}).get("rows", [])}
    for name, (key, control) in CONTROL_ROWS_OF.items():
        r = rows.get(key)
        if r is not None and number(r.get("relative_percent")):
            parts.append(f"{name} {r['relative_percent']:+.0f}% against {control} ({verdict_text(r)})")
    if not parts:
        return ""
    return ("Morphological intelligence (the learning delta of evolving bodies above that of their fixed-body "
            "control): " + "; ".join(parts) + ".")


def what_this_shows(summary: dict) -> list[str]:
    """The box's sentences, in order."""
    lines = [runs_sentence(summary), strength_sentence(summary), *findings_sentences(summary),
             controls_note(summary), fitness_sentence(summary), learning_sentence(summary),
             scale_text(summary.get("fitness_scale"))]
    return [line for line in lines if line]
