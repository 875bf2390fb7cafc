#!/usr/bin/env python3
"""The report's page in a real browser: headless Chromium opens index.html of a report on
synthetic bags of all four systems; every figure on the page must load, no figure may be
empty (a single colour), the page is valid HTML (tidy), and the video of each system's best robot
is drawn from its recorded motion and lasts its recorded path."""
import json
import re
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import matplotlib.image as mpimg
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report_test_helpers import SCRIPTS, load_script, chromium  # noqa: E402


class ReportPageTest(unittest.TestCase):
    def test_every_figure_loads_and_shows_something(self):
        browser = chromium()
        self.assertIsNotNone(browser, "Chromium is not installed (Debian package chromium)")
        make_test_bags = load_script("make_test_bags")
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            settings = make_test_bags.Settings(population=6, offspring=3, generations=4, samples=8)
            truths = make_test_bags.make_bags(tmp / "bags", runs=2, settings=settings)
            out = tmp / "report"
            result = subprocess.run([sys.executable, str(SCRIPTS / "report.py"), *[t.bag for t in truths],
                                     "--out", str(out), "--video"], capture_output=True, text=True, timeout=900)
            self.assertEqual(result.returncode, 0, result.stderr)
            page = out / "index.html"
            dom = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu",
                                  "--allow-file-access-from-files", "--virtual-time-budget=10000", "--dump-dom",
                                  page.as_uri()],
                                 capture_output=True, text=True, timeout=300)
            self.assertEqual(dom.returncode, 0, dom.stderr[-2000:])
            html = dom.stdout
            checked = re.search(r'data-images-checked="(\d+)"', html)
            self.assertIsNotNone(checked, "the page's load check did not run: " + html[:500])
            images = re.findall(r"<img[^>]*>", html)
            self.assertEqual(int(checked.group(1)), len(images))
            self.assertGreaterEqual(len(images), 10)
            for img in images:
                self.assertIn('data-loaded="yes"', img, img)
                source = re.search(r'src="([^"]+)"', img).group(1)
                pixels = mpimg.imread(str(out / source))
                self.assertGreater(float(np.std(pixels)), 0.01, f"{source} is a single colour")
            # The page with its videos is valid HTML.
            tidy = subprocess.run(["tidy", "-q", "-e", str(page)], capture_output=True, text=True, timeout=60)
            self.assertEqual((tidy.stdout + tidy.stderr).strip(), "")
            # The videos: one per system, drawn from the recorded motion (25 Hz over the 1.4 s of the
            # 8 samples at 5 Hz: 36 frames), as long as the recorded path.
            videos = re.findall(r"<video[^>]*src=\"([^\"]+)\"", html)
            self.assertEqual(sorted(videos), sorted(f"best_{mode}.mp4" for mode in make_test_bags.MODES))
            summary = json.loads((out / "summary.json").read_text())
            for video in summary["videos"]:
                self.assertEqual(video["source"], "its recorded motion (25 Hz)")
                self.assertEqual((video["frames"], video["rate"]), (36, 25.0))
            for video in videos:
                probe = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "format=duration", "-of",
                                        "default=noprint_wrappers=1:nokey=1", str(out / video)],
                                       capture_output=True, text=True, timeout=60)
                self.assertEqual(probe.returncode, 0, probe.stderr)
                self.assertAlmostEqual(float(probe.stdout.strip()), 1.4, delta=0.2)


if __name__ == "__main__":
    unittest.main()
