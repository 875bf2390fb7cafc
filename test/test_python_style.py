#!/usr/bin/env python3
"""flake8 (pycodestyle and pyflakes) on every Python file of the repository, with the settings of
its .flake8: *.py files and the commands without a suffix whose first line names python. A
finding fails the test and is listed, file:line:column code text."""
import shutil
import subprocess
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from source_tree import source_files  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def is_python(path):
    """A *.py file, or a command without a suffix whose first line names python."""
    if path.suffix == ".py":
        return True
    if path.suffix or not path.is_file():
        return False
    with open(path, "rb") as f:
        first = f.readline(200)
    return first.startswith(b"#!") and b"python" in first


class PythonStyleTest(unittest.TestCase):
    def test_flake8_finds_nothing(self):
        flake8 = shutil.which("flake8")
        self.assertIsNotNone(flake8, "flake8 is not installed (make deps installs it)")
        files = source_files(ROOT, is_python)
        self.assertIn(ROOT / "lamarck_evolution" / "scripts" / "export_robot", files)
        self.assertIn(ROOT / "lamarck_evolution" / "src" / "lamarck_report" / "command.py", files)
        names = [str(path.relative_to(ROOT)) for path in files]
        result = subprocess.run([flake8, "--config", str(ROOT / ".flake8"), *names], cwd=ROOT,
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, f"flake8 on {len(files)} files:\n{result.stdout}{result.stderr}")


if __name__ == "__main__":
    unittest.main()
