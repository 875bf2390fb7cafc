#!/usr/bin/env python3
"""progress_display.py without ROS: durations as the evolver writes them, the countdown, the line
cut to the terminal, plain lines at most every --interval seconds when not on a terminal, and
the end of the display with the run's last message."""
import sys
import io
import unittest
from pathlib import Path
from types import SimpleNamespace

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report_test_helpers import load_script  # noqa: E402


display = load_script("progress_display")


def progress(**fields):
    msg = dict(mode="lamarckian", generation=3, generations=30, individuals_done=12, individuals_total=25,
               best_fitness=0.12345, mean_fitness=0.05, evaluations_per_second=41.25, eta_seconds=7200.0,
               eta_generation_seconds=125.0)
    msg.update(fields)
    return SimpleNamespace(**msg)


class FakeClock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


class ProgressDisplayTest(unittest.TestCase):
    def test_durations_as_the_evolver_writes_them(self):
        # The same cases as the core's formatDuration test.
        self.assertEqual(display.format_duration(0.0), "0 s")
        self.assertEqual(display.format_duration(44.6), "45 s")
        self.assertEqual(display.format_duration(59.6), "1 min 00 s")
        self.assertEqual(display.format_duration(12 * 60 + 5), "12 min 05 s")
        self.assertEqual(display.format_duration(3 * 3600 + 7 * 60 + 59), "3 h 07 min")
        self.assertEqual(display.format_duration(2 * 86400 + 4 * 3600 + 1), "2 d 04 h")
        self.assertEqual(display.format_duration(-1.0), "unknown")
        self.assertEqual(display.format_duration(float("nan")), "unknown")

    def test_line_and_countdown(self):
        line = display.format_line(progress(), since=5.0)
        # The fourth of 30 generations (index 3), counted as the evolver's lines count it.
        self.assertEqual(line, "generation 4 of 30 | 12/25 learned | left: 2 min 00 s (gen), 1 h 59 min (run) | "
                               "best 0.1235 | "
                               "41.2 evals/s | lamarckian")
        self.assertEqual(display.counted_down(-1.0, 100.0), -1.0)  # unknown stays unknown
        self.assertEqual(display.counted_down(10.0, 100.0), 0.0)
        self.assertIn("left: unknown (gen), unknown (run)",
                      display.format_line(progress(eta_seconds=-1.0, eta_generation_seconds=-1.0)))

    def test_terminal_line_never_wraps(self):
        out = io.StringIO()
        screen = display.Display("/lamarckian_1/progress", True, 30.0, out=out, clock=FakeClock(), width=60)
        screen.draw()
        self.assertEqual(out.getvalue(), display.CLEAR_LINE + "waiting for progress on /lamarckian_1/progress")
        screen.on_progress(progress())
        last = out.getvalue().split(display.CLEAR_LINE)[-1]
        self.assertLess(len(last), 60)
        self.assertTrue(last.startswith("generation 4 of 30 | 12/25 learned"))
        self.assertNotIn("\n", out.getvalue())

    def test_plain_lines_at_most_every_interval(self):
        out = io.StringIO()
        clock = FakeClock()
        plain = display.Display("progress", False, 30.0, out=out, clock=clock)
        plain.draw()
        self.assertEqual(out.getvalue(), "")  # nothing before the first message
        for t in range(0, 100):
            clock.now = float(t)
            plain.on_progress(progress(individuals_done=t % 26))
        lines = out.getvalue().splitlines()
        self.assertEqual(len(lines), 4)  # at 0, 30, 60 and 90 s
        self.assertTrue(all(line.startswith("generation 4 of 30") for line in lines))
        silent = io.StringIO()
        quiet = display.Display("progress", False, 0.0, out=silent, clock=clock)
        quiet.on_progress(progress())
        self.assertEqual(silent.getvalue(), "")

    def test_the_display_ends_with_the_run(self):
        out = io.StringIO()
        clock = FakeClock()
        plain = display.Display("progress", False, 30.0, out=out, clock=clock)
        plain.on_progress(progress())
        self.assertFalse(plain.finished)
        clock.now = 1.0  # within the interval: the last line is written all the same
        plain.on_progress(progress(finished=True, generation=29))
        self.assertTrue(plain.finished)
        lines = out.getvalue().splitlines()
        self.assertEqual(len(lines), 2)
        self.assertEqual(lines[-1], "run complete: 30 generations | best 0.1235 | lamarckian")


if __name__ == "__main__":
    unittest.main()
