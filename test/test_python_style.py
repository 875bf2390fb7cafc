#!/usr/bin/env python3
"""flake8 (pycodestyle and pyflakes) on every Python file of the repository, with the settings of
its .flake8: *.py files and the commands without a suffix whose first line names python. A
finding fails the test and is listed, file:line:column code text."""
import shutil
import subprocess
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Build, install and result trees are not sources (as in .flake8 and .gitignore).
SKIPPED = {".git", "build", "devel", "install", "results", "__pycache__"}


def python_files(root):
    found = []
    for path in sorted(root.iterdir()):
        if path.name in SKIPPED or path.is_symlink():
            continue
        if path.is_dir():
            found += python_files(path)
        elif path.suffix == ".py":
            found.append(path)
        elif not path.suffix and path.is_file():
            with open(path, "rb") as f:
                first = f.readline(200)
            if first.startswith(b"#!") and b"python" in first:
                found.append(path)
    return found


class PythonStyleTest(unittest.TestCase):
    def test_flake8_finds_nothing(self):
        flake8 = shutil.which("flake8")
        self.assertIsNotNone(flake8, "flake8 is not installed (make deps installs it)")
        files = python_files(ROOT)
        self.assertIn(ROOT / "lamarck_evolution" / "scripts" / "export_robot", files)
        self.assertIn(ROOT / "lamarck_evolution" / "src" / "lamarck_report" / "command.py", files)
        names = [str(path.relative_to(ROOT)) for path in files]
        result = subprocess.run([flake8, "--config", str(ROOT / ".flake8"), *names], cwd=ROOT,
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, f"flake8 on {len(files)} files:\n{result.stdout}{result.stderr}")


if __name__ == "__main__":
    unittest.main()
