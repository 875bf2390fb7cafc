"""The report's list of the best robots of each system: the fittest of the last generations,
with what a user needs to look at one (its bag and id; summary.json adds the command that replays it)."""

from __future__ import annotations

import html
from pathlib import PurePath
from typing import TYPE_CHECKING

from .figures import best_final

if TYPE_CHECKING:
    from .stats import System

BEST_LISTED = 5
HEADER = ("system", "rank", "id", "generation", "fitness", "seed", "bag")


def best_robots(systems: list[System]) -> list[dict]:
    """Per system, the BEST_LISTED fittest robots of the last generations of all its runs."""
    rows = []
    for system in systems:
        for rank, (run, robot) in enumerate(best_final(system, BEST_LISTED, lambda robot: True), start=1):
            rows.append({"system": system.name, "rank": rank, "id": robot.id, "generation": robot.generation,
                         "fitness": robot.fitness_after, "seed": run.seed, "bag": run.bag,
                         "replay": f"roslaunch lamarck_evolution replay.launch bag:={run.bag} id:={robot.id}"})
    return rows


def cells(row: dict) -> tuple[str, ...]:
    """A row of the table: the bag by its file name (the pages list each bag's path once)."""
    return (row["system"], str(row["rank"]), str(row["id"]), str(row["generation"]), f"{row['fitness']:.4g}",
            str(row["seed"]), PurePath(row["bag"]).name)


def markdown(rows: list[dict]) -> str:
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += ["| " + " | ".join(f"`{c}`" if k == 6 else c for k, c in enumerate(cells(row))) + " |" for row in rows]
    return "\n".join(lines)


def html_table(rows: list[dict]) -> str:
    esc = html.escape
    head = "".join(f"<th>{esc(h)}</th>" for h in HEADER)
    body = "".join("<tr>" + "".join(f"<td title='{esc(row['bag'])}'><code>{esc(c)}</code></td>" if k == 6
                                    else f"<td>{esc(c)}</td>" for k, c in enumerate(cells(row))) + "</tr>"
                   for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
