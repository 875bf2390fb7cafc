"""The repository's own files, for the style tests: every file under the root that `keep`
accepts, in sorted order, outside the build, install and result trees (as .gitignore) and
without following symbolic links."""
from pathlib import Path

SKIPPED = {".git", "build", "devel", "install", "results", "__pycache__"}


def source_files(root: Path, keep) -> list:
    found = []
    for path in sorted(root.iterdir()):
        if path.name in SKIPPED or path.is_symlink():
            continue
        if path.is_dir():
            found += source_files(path, keep)
        elif keep(path):
            found.append(path)
    return found
