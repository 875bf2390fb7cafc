#!/usr/bin/env python3
"""docs/ shows the study as its committed run summaries make it (scripts/study_docs.py): the tables
of docs/study.md are those report.py --summaries prints, number for number, the paragraph that
quotes them quotes only their numbers, and every picture of docs/images was made from today's
summaries and report code."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import study_docs  # noqa: E402


def check(root):
    return subprocess.run([sys.executable, os.path.join(root, "scripts", "study_docs.py"), "--check"],
                          capture_output=True, text=True)


class StudyDocsTest(unittest.TestCase):
    def test_the_docs_are_made_from_todays_summaries_and_code(self):
        done = check(ROOT)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)

    def test_the_study_page_shows_the_reports_tables_number_for_number(self):
        with open(os.path.join(ROOT, study_docs.STUDY_PAGE)) as stream:
            shown = study_docs.page_tables(stream.read())
        for directory in study_docs.FIGURES:
            with tempfile.TemporaryDirectory() as out:
                made = study_docs.report(directory, out)
            for name in study_docs.TABLES:
                self.assertIn((directory, name), shown, "docs/study.md has no %s table of %s" % (name, directory))
                self.assertEqual(shown[(directory, name)], made[name], "%s table of %s" % (name, directory))

    def test_every_quoted_block_of_a_section_is_held_to_its_tables(self):
        def block(name, *lines):
            return [study_docs.BEGIN % ("docs/study/x", name), *lines, study_docs.END, ""]
        name = next(iter(study_docs.TABLES))
        page = "\n".join(block(name, "| a | b |", "|---|---|", "| 0.3338 | 219 | 1.62e-07 |")
                         + block(study_docs.QUOTED, "The mean was 0.334, and 0.71 was never shown.")
                         + ["Other text: 0.9."]
                         + block(study_docs.QUOTED, "Later 0.33 over 219 runs, p 1.62e-07, not 1.7e-07."))
        self.assertEqual(study_docs.unquoted_numbers(page), {"docs/study/x": [0.71, 1.7e-07]})
        with self.assertRaises(ValueError):
            study_docs.marked_blocks(page + "\n".join(block(name, "| 1 |")))

    def test_the_check_names_a_summary_changed_or_added_and_a_stray_picture(self):
        with tempfile.TemporaryDirectory() as root:
            for part in ("scripts/study_docs.py", "lamarck_evolution/scripts/report.py", "docs"):
                source, target = os.path.join(ROOT, part), os.path.join(root, part)
                os.makedirs(os.path.dirname(target), exist_ok=True)
                (shutil.copytree if os.path.isdir(source) else shutil.copyfile)(source, target)
            shutil.copytree(os.path.join(ROOT, study_docs.REPORT_CODE), os.path.join(root, study_docs.REPORT_CODE))
            self.assertEqual(check(root).returncode, 0, check(root).stdout)
            directory = next(iter(study_docs.FIGURES))
            first = sorted(os.listdir(os.path.join(root, directory)))[0]
            with open(os.path.join(root, directory, first), "a") as stream:
                stream.write("\n")
            shutil.copyfile(os.path.join(root, directory, first), os.path.join(root, directory, "lamarckian_999.json"))
            open(os.path.join(root, "docs", "images", "old.png"), "w").close()
            # The quoted answer says a number its tables do not show.
            page = os.path.join(root, study_docs.STUDY_PAGE)
            with open(page) as stream:
                text = stream.read()
            begin = study_docs.BEGIN % (directory, study_docs.QUOTED)
            self.assertIn(begin, text, "docs/study.md quotes no answer of %s" % directory)
            head, _, quoted = text.partition(begin)
            with open(page, "w") as stream:
                stream.write(head + begin + quoted.replace(" each)", " each; 0.0123456)", 1))
            done = check(root)
            self.assertEqual(done.returncode, 1)
            self.assertIn("input %s/%s has changed" % (directory, first), done.stdout)
            self.assertIn("input %s/lamarckian_999.json is new" % directory, done.stdout)
            self.assertIn("picture docs/images/old.png is not made by scripts/study_docs.py", done.stdout)
            self.assertIn("the quoted paragraph of %s in docs/study.md says 0.0123456" % directory, done.stdout)
            self.assertIn("run `make study-docs`", done.stdout)


if __name__ == "__main__":
    unittest.main()
