"""The report's list of the best robots of each system: the fittest of the last generations,
with what a user needs to look at one (its bag and id, and the command that replays it)."""

from __future__ import annotations

import html
from typing import TYPE_CHECKING

from .figures import best_final

if TYPE_CHECKING:
    from .stats import System

BEST_LISTED = 5
HEADER = ("system", "rank", "id", "generation", "fitness", "bag", "replay")


def best_robots(systems: list[System]) -> list[dict]:
    """Per system, the BEST_LISTED fittest robots of the last generations of all its runs."""
    rows = []
    for system in systems:
        for rank, (run, robot) in enumerate(best_final(system, BEST_LISTED, lambda robot: True), start=1):
            rows.append({"system": system.name, "rank": rank, "id": robot.id, "generation": robot.generation,
                         "fitness": robot.fitness_after, "bag": run.bag,
                         "replay": f"roslaunch lamarck_evolution replay.launch bag:={run.bag} id:={robot.id}"})
    return rows


def cells(row: dict) -> tuple[str, ...]:
    return (row["system"], str(row["rank"]), str(row["id"]), str(row["generation"]), f"{row['fitness']:.4g}",
            row["bag"], row["replay"])


def markdown(rows: list[dict]) -> str:
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += ["| " + " | ".join(f"`{c}`" if k >= 5 else c for k, c in enumerate(cells(row))) + " |" for row in rows]
    return "\n".join(lines)


def html_table(rows: list[dict]) -> str:
    esc = html.escape
    head = "".join(f"<th>{esc(h)}</th>" for h in HEADER)
    body = "".join("<tr>" + "".join(f"<td><code>{esc(c)}</code></td>" if k >= 5 else f"<td>{esc(c)}</td>"
                                    for k, c in enumerate(cells(row))) + "</tr>" for row in rows)
    return f"<table><tr>{head}</tr>{body}</table>"
