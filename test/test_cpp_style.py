#!/usr/bin/env python3
"""clang-format on every C++ file of the repository, with the settings of its .clang-format
(Google style, 120 columns): a file it would change fails the test, listed with the first lines
it would change."""
import shutil
import subprocess
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from source_tree import source_files  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SUFFIXES = {".cpp", ".hpp", ".h", ".cc"}


class CppStyleTest(unittest.TestCase):
    def test_clang_format_changes_nothing(self):
        clang_format = shutil.which("clang-format")
        self.assertIsNotNone(clang_format, "clang-format is not installed (make deps installs it)")
        files = source_files(ROOT, lambda path: path.suffix in SUFFIXES)
        self.assertIn(ROOT / "lamarck_sim" / "include" / "lamarck_sim" / "sim_server.hpp", files)
        off = []
        for path in files:
            result = subprocess.run([clang_format, "--dry-run", "--Werror", str(path)], cwd=ROOT,
                                    capture_output=True, text=True, timeout=60)
            if result.returncode != 0:
                off.append("%s:\n%s" % (path.relative_to(ROOT), "\n".join(result.stderr.splitlines()[:6])))
        message = "clang-format would change %d of %d files:\n%s" % (len(off), len(files), "\n".join(off))
        self.assertEqual(off, [], message)


if __name__ == "__main__":
    unittest.main()
