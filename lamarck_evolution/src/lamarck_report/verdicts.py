"""The verdicts of the findings' rows: Holm's correction within each family, the verdict rules,
and for an unresolved row the runs per system that would resolve it.

Verdicts:
    as in the paper             the test resolves the difference (or the equivalence) the paper
                                reports, in the paper's direction
    the opposite                it resolves the other way: a difference against the paper's
                                direction, equivalence where the paper finds a difference, or a
                                difference where it finds none
    not resolved at this scale  neither; the row names the runs per system that a power
                                calculation from the observed (bias-corrected) effect says would
                                resolve it, or says that no effect worth a study was seen; or it
                                names why nothing can be resolved (one run, no spread between
                                runs, a singular covariance)
    not tested                  the bags lack a system or a measure the row needs
"""

from __future__ import annotations

import math

import numpy as np

from . import inference as inf
from . import power

AS_IN_PAPER = "as in the paper"
OPPOSITE = "the opposite"
NOT_RESOLVED = "not resolved at this scale"
NOT_TESTED = "not tested"

# What a row claims about a - b (or about one system's values, for a one-sample row).
HIGHER, LOWER, DIFFERS, SAME = "higher", "lower", "differs", "same"

PRIMARY, SECONDARY = "primary", "secondary"
# The primary endpoints, named before the data (docs/study.md): Holm-corrected on their own.
PRIMARY_ROWS = ("final_mean_fitness", "newborn_fitness_before", "inheritance_gain")
NO_STUDY = "no effect seen worth a study"
NO_EFFECT_SIZE = "too few runs for an unbiased effect size: no power calculation"


def hypotheses(r: dict) -> int:
    """The tests a row adds to its family: its difference, and its equivalence for a claim of
    (no) difference."""
    return 2 if r["claim"] in (SAME, DIFFERS) else 1


def resolve(rows: list[dict]) -> dict:
    """Holm within each family over the p (and equivalence p) the rows have, then each row's
    verdict. A family's size m counts the hypotheses of every row the bags can test (with one run
    per system none has a p yet, but the power calculation is for this same table); the power
    calculation uses alpha / m, Holm's strictest step. Returns {family: m}."""
    families = {}
    for family in (PRIMARY, SECONDARY):
        members = [r for r in rows if r["family"] == family]
        slots = [(r, key) for r in members for key in ("p", "p_equivalence")]
        adjusted = inf.holm([r[key] for r, key in slots])
        for (r, key), value in zip(slots, adjusted):
            r[key + "_holm"] = value
        m = max(1, sum(hypotheses(r) for r in members if r.get("verdict") != NOT_TESTED))
        families[family] = m
        for r in members:
            r["family_m"] = m
            if "verdict" in r:
                r.setdefault("seeds_to_resolve", None)
                continue
            r.update(verdict_of(r, inf.ALPHA / m))
    return families


def verdict_of(r: dict, alpha_power: float) -> dict:
    """The verdict, and when unresolved the runs per system to resolve it (the fewer of those that
    would show the observed effect and, for claims of (no) difference, its equivalence).
    Equivalence is looked at before significance: a tiny difference resolved by tiny spread is
    no evidence against a claim of no difference."""
    unresolved = {"verdict": NOT_RESOLVED, "seeds_to_resolve": None}
    if r["reason"]:
        return unresolved
    if not np.isfinite(r["p"]):
        return {**unresolved, "reason": r["note"] or "no test could be made"}
    claim, alpha = r["claim"], inf.ALPHA
    significant = r["p_holm"] < alpha
    equivalent = np.isfinite(r["p_equivalence_holm"]) and r["p_equivalence_holm"] < alpha
    if claim in (DIFFERS, SAME):
        if equivalent:
            return {"verdict": AS_IN_PAPER if claim == SAME else OPPOSITE, "seeds_to_resolve": None}
        if significant:
            return {"verdict": AS_IN_PAPER if claim == DIFFERS else OPPOSITE, "seeds_to_resolve": None}
    elif significant:
        wanted = 1 if claim == HIGHER else -1
        return {"verdict": AS_IN_PAPER if np.sign(r["difference"]) == wanted else OPPOSITE,
                "seeds_to_resolve": None}
    multivariate = r["power_kind"] in (power.HOTELLING, power.HOTELLING_PAIRED)
    size = r.get("d2_unbiased", math.nan) if multivariate else r["effect"]
    if not (np.isfinite(size) or np.isinf(size)):
        return {**unresolved, "resolve_by": NO_EFFECT_SIZE}
    options = [("to show the difference", runs_to_detect(r, alpha_power))]
    if claim in (DIFFERS, SAME) and not multivariate:
        # A paired row's margin in units of its g_z; otherwise the bound in pooled sd, the unit of g.
        bound = inf.EQUIVALENCE_BOUND
        if r["power_kind"] == power.PAIRED:
            bound = r.get("equivalence_bound_z", bound)
        equivalence = power.runs_for_equivalence(r["effect"], r["power_kind"], alpha_power, bound=bound)
        options.append(("to show equivalence", equivalence))
    options = [(how, n) for how, n in options if n is not None]
    if not options:
        return {**unresolved, "resolve_by": NO_STUDY}
    how, n = min(options, key=lambda option: option[1])
    return {**unresolved, "seeds_to_resolve": n, "resolve_by": how}


def runs_to_detect(r: dict, alpha: float):
    if r["power_kind"] in (power.HOTELLING, power.HOTELLING_PAIRED):
        return power.runs_for_hotelling(r.get("d2_unbiased", math.nan), r.get("dims", 2), alpha,
                                        paired=r["power_kind"] == power.HOTELLING_PAIRED)
    return power.runs_to_detect(r["effect"], r["power_kind"], alpha)


def method(families: dict) -> dict:
    return {"alpha": inf.ALPHA, "families": families, "primary": list(PRIMARY_ROWS), "correction": "Holm",
            "power": power.POWER, "max_runs": power.MAX_RUNS, "confidence": inf.CONFIDENCE,
            "equivalence_bound": inf.EQUIVALENCE_BOUND, "bootstrap_replicates": inf.BOOTSTRAP_REPLICATES,
            "bootstrap_seed": inf.BOOTSTRAP_SEED, "bca_min_runs": inf.BCA_MIN_RUNS,
            "bca_coverage": inf.BCA_COVERAGE}
