#!/usr/bin/env python3
"""The report says what its figures show: reports of synthetic bags, opened in headless
Chromium, against what each figure has drawn (its confidence bands counted on the figure
itself, data-bands) and the runs given (data-runs):
  - a caption speaks of bands exactly when its figure has some; with one run per system no
    figure has any, and the box "What this shows" says that one run per system shows nothing;
  - every caption names the runs behind it, and those are the bags given;
  - "morphological intelligence" appears only when the fixed-body controls were run;
  - the fitness scale is computed from the task (2.546: both targets along the straight path);
  - the page is valid HTML (tidy finds nothing);
  - a bag without motions gets no video, and the report says why.
And the parts under them: which curves coincide, and labels moved apart until none overlaps.

    source devel/setup.bash && /usr/bin/python3 lamarck_evolution/test/test_report_truth.py
"""
import html
import json
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np
import yaml
from lamarck_report.captions import coincidence_text
from lamarck_report.morphology import spread_labels
from lamarck_report.plotting import plt
from lamarck_report.scale import fitness_scale

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report_test_helpers import SCRIPTS, load_script, chromium  # noqa: E402

CONFIG = Path(__file__).resolve().parents[2] / "config"
# The figures drawn per generation with a band per system where it has two or more runs.
BANDED = ("fitness_mean_max", "parents_vs_offspring", "learning_delta", "traits", "tree_distance_generations",
          "inheritance_gain",
          "diversity")


def report(bags, out, *options):
    result = subprocess.run([sys.executable, str(SCRIPTS / "report.py"), *map(str, bags), "--out", str(out),
                             *options], capture_output=True, text=True, timeout=900)
    if result.returncode != 0:
        raise AssertionError(result.stderr[-3000:])
    return json.loads((out / "summary.json").read_text())


def rendered_page(page):
    """The page as headless Chromium has it after loading (its script run)."""
    browser = chromium()
    if browser is None:
        raise AssertionError("Chromium is not installed (Debian package chromium)")
    dom = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
                          "--virtual-time-budget=10000", "--dump-dom", page.as_uri()],
                         capture_output=True, text=True, timeout=300)
    if dom.returncode != 0:
        raise AssertionError(dom.stderr[-2000:])
    return dom.stdout


def figures_of(dom):
    """(id, bands, {system: runs}, caption text) of every figure of the page."""
    found = []
    for attributes, caption in re.findall(r"<figure ([^>]*data-bands[^>]*)>.*?<figcaption>(.*?)</figcaption>",
                                          dom, re.S):
        fields = dict(re.findall(r'([\w-]+)="([^"]*)"', attributes))
        runs = dict(item.split(":") for item in fields["data-runs"].split(",") if item)
        found.append((fields["id"], int(fields["data-bands"]), {k: int(v) for k, v in runs.items()},
                      html.unescape(re.sub(r"<[^>]+>", "", caption))))
    return found


def box_of(dom):
    match = re.search(r'<section id="what-this-shows">(.*?)</section>', dom, re.S)
    return html.unescape(re.sub(r"<[^>]+>", " ", match.group(1))) if match else ""


def tidy_findings(page):
    """What tidy says about the page (nothing for valid HTML)."""
    tidy = shutil.which("tidy")
    if tidy is None:
        raise AssertionError("tidy is not installed (make deps installs it)")
    result = subprocess.run([tidy, "-q", "-e", "--drop-empty-elements", "no", str(page)], capture_output=True,
                            text=True, timeout=60)
    return (result.stdout + result.stderr).strip()


class CaptionsTellTheTruth(unittest.TestCase):
    maxDiff = None

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="test_report_truth_"))
        make_test_bags = load_script("make_test_bags")
        cls.make_test_bags = make_test_bags
        settings = make_test_bags.Settings(population=6, offspring=3, generations=4, samples=8)
        cls.settings = settings
        cls.single = make_test_bags.make_bags(cls.tmp / "single", runs=1, systems=("lamarckian", "darwinian"),
                                              settings=settings)
        cls.double = make_test_bags.make_bags(cls.tmp / "double", runs=2, settings=settings)
        cls.single_summary = report([t.bag for t in cls.single], cls.tmp / "single_report", "--no-pictures")
        cls.double_summary = report([t.bag for t in cls.double], cls.tmp / "double_report", "--no-pictures")
        cls.single_dom = rendered_page(cls.tmp / "single_report" / "index.html")
        cls.double_dom = rendered_page(cls.tmp / "double_report" / "index.html")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def check_captions(self, dom, runs_given):
        figures = figures_of(dom)
        self.assertGreaterEqual(len(figures), 9)
        for figure_id, bands, runs, caption in figures:
            with self.subTest(figure=figure_id):
                # The band rule: words on bands exactly when the figure has bands.
                self.assertEqual("Bands: 95% confidence intervals" in caption, bands > 0, caption)
                if figure_id.removeprefix("figure-") in BANDED:
                    self.assertEqual("No confidence bands" in caption, bands == 0, caption)
                # The count rule: the runs behind the figure are the bags given, and the caption says so.
                self.assertEqual(runs, {name: runs_given[name] for name in runs}, caption)
                if len(set(runs.values())) == 1:
                    n = next(iter(runs.values()))
                    self.assertIn(f"{n} run{'s' if n != 1 else ''} of each system.", caption)
                else:
                    self.assertIn("Runs: " + ", ".join(f"{k} {v}" for k, v in runs.items()) + ".", caption)
        return figures

    def test_one_run_per_system_draws_no_band_and_says_it_shows_nothing(self):
        figures = self.check_captions(self.single_dom, {"lamarckian": 1, "darwinian": 1})
        self.assertEqual([f[0] for f in figures if f[1]], [])
        for _, _, _, caption in figures:
            self.assertNotIn("confidence intervals over runs", caption)
        box = box_of(self.single_dom)
        self.assertIn("One run per system shows nothing", box)
        self.assertIn("lamarckian: 1 run (seed 1); darwinian: 1 run (seed 1)", box)
        self.assertIn("None of the", box)

    def test_two_runs_per_system_draw_bands_and_say_so(self):
        figures = self.check_captions(self.double_dom, {mode: 2 for mode in self.make_test_bags.MODES})
        banded = {f[0].removeprefix("figure-") for f in figures if f[1]}
        self.assertEqual(banded, set(BANDED))
        box = box_of(self.double_dom)
        self.assertNotIn("One run per system shows nothing", box)
        self.assertIn("At least 2 runs per system", box)

    def test_trajectory_counts_are_those_drawn(self):
        caption = next(f[3] for f in figures_of(self.double_dom) if f[0] == "figure-trajectories")
        drawn = min(20, self.settings.population * 2)  # the final populations of 2 runs, every robot with a path
        for mode in self.make_test_bags.MODES:
            self.assertIn(f"{drawn} of {mode}", caption)

    def test_morphological_intelligence_only_with_the_controls(self):
        self.assertNotIn("morphological intelligence", self.single_dom.lower())
        page = (self.tmp / "single_report" / "summary.md").read_text().lower()
        self.assertNotIn("morphological intelligence", page)
        self.assertIn("needs the fixed-body control runs", box_of(self.single_dom))
        self.assertIn("morphological intelligence", self.double_dom.lower())
        self.assertIn("Morphological intelligence", box_of(self.double_dom))

    def test_the_fitness_scale_is_that_of_the_task(self):
        scale = self.single_summary["fitness_scale"]
        self.assertAlmostEqual(scale["all_targets_through_centres"], 0.9 * 2 * 2 ** 0.5, places=9)
        self.assertGreater(scale["all_targets_at_most"], scale["all_targets_through_centres"])
        box = box_of(self.single_dom)
        self.assertIn("2.546", box)
        self.assertIn("Standing still scores 0", box)
        # The paper's task, read from the shipped configuration.
        task = yaml.safe_load((CONFIG / "paper.yaml").read_text())["task"]
        self.assertEqual(round(fitness_scale(task)["all_targets_through_centres"], 3), 2.546)

    def test_the_pages_are_valid_html(self):
        for name in ("single_report", "double_report"):
            with self.subTest(page=name):
                self.assertEqual(tidy_findings(self.tmp / name / "index.html"), "")
                page = (self.tmp / name / "index.html").read_text()
                ids = re.findall(r"id='([^']+)'", page)
                self.assertEqual(len(ids), len(set(ids)), "duplicate ids")
                self.assertNotIn("`", page.split("<script>")[0], "Markdown backticks in the HTML")

    def test_a_bag_without_motions_gives_no_video_and_says_why(self):
        settings = self.make_test_bags.Settings(population=4, offspring=2, generations=2, samples=8, motions=False)
        bags = self.make_test_bags.make_bags(self.tmp / "old", runs=1, systems=("lamarckian",), settings=settings)
        summary = report([t.bag for t in bags], self.tmp / "old_report", "--no-pictures", "--video")
        self.assertEqual(summary["videos"], [])
        self.assertTrue(any("holds no recorded motion of robot" in w for w in summary["warnings"]),
                        summary["warnings"])


class CaptionParts(unittest.TestCase):
    def test_coinciding_curves_are_named(self):
        x = np.arange(4.0)
        same = coincidence_text([("a", x, np.array([1.0, 2, 3, 4])), ("b", x, np.array([1.0, 2, 3, 4]))])
        self.assertIn("The a and b curves coincide at every generation", same)
        start = coincidence_text([("a", x, np.array([1.0, 2, 3, 4])), ("b", x, np.array([1.0, 2.5, 3.5, 4.5]))])
        self.assertIn("coincide at generation 0 (identical values)", start)
        self.assertEqual(coincidence_text([("a", x, x + 1), ("b", x, x + 1.5)]), "")

    def test_labels_are_moved_apart_until_none_overlaps(self):
        fig, ax = plt.subplots(figsize=(4, 4))
        ax.set_xlim(-1, 1)
        ax.set_ylim(-1, 1)
        texts = [ax.text(0.1, 0.1 + 0.01 * k, f"label number {k}", fontsize=8, ha="center") for k in range(4)]
        renderer = fig.canvas.get_renderer()
        self.assertTrue(texts[0].get_window_extent(renderer).overlaps(texts[1].get_window_extent(renderer)))
        self.assertTrue(spread_labels(ax, texts))
        boxes = [t.get_window_extent(renderer) for t in texts]
        for i in range(len(boxes)):
            for j in range(i + 1, len(boxes)):
                self.assertFalse(boxes[i].overlaps(boxes[j]), (i, j))
        plt.close(fig)


if __name__ == "__main__":
    unittest.main()
