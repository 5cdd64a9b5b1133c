"""The repository is self-contained: the thesis's files the tests read are inside it, and no file names a path of one machine."""

import hashlib
import os
import re
import subprocess
from pathlib import Path

from tests.thesis_paths import FIGURES_DIR, THESIS_DIR

ROOT = Path(__file__).resolve().parent.parent

# A home directory, a mount, or the directory this machine keeps the project in: none means
# anything in another clone.  The lookbehind lets a URL's path (github.com/home/...) pass.
MACHINE_PATH = re.compile(rb"(?<![\w.~-])/(?:work|root|home|Users|mnt)/")


def tracked_files() -> list:
    """The repository's files, as git lists them (or, without git, every file outside dot-directories)."""
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True, timeout=60).stdout
        return [ROOT / name for name in out.decode().split("\0") if name]
    except (OSError, subprocess.CalledProcessError):
        return [Path(d) / f for d, dirs, files in os.walk(ROOT)
                for f in files if not any(part.startswith(".") for part in Path(d).relative_to(ROOT).parts)]


def machine_paths(data: bytes, forbidden=()) -> list:
    """(line number, line) of each line of `data` that names a machine's path or one of `forbidden`."""
    hits = []
    for n, line in enumerate(data.splitlines(), 1):
        if MACHINE_PATH.search(line) or any(f in line for f in forbidden):
            hits.append((n, line.decode(errors="replace").strip()[:120]))
    return hits


def test_the_pattern_tells_a_machine_path_from_a_portable_one():
    """Absolute home and work directories are caught; repo-relative paths and URLs are not."""
    # The machine paths are spelled in pieces, so that this file does not name one itself.
    text = (b";;; /" + b"work/shared/thesis/appendix-1.lisp\n"
            b"see tests/golden/thesis/appendix-1.lisp\n"
            b"https://github.com/home/x and ~/work/y\n"
            b'Path("/' + b'root/.cache")\n'
            b"cloned at /tmp/clone/hairry\n")
    assert [n for n, _ in machine_paths(text, [b"/tmp/clone/hairry"])] == [1, 4, 5]


def test_no_file_names_a_path_of_this_machine():
    """No tracked file (code, docs, domain files, results) names /work, /root, /home, ... or the clone's own location."""
    forbidden = [str(ROOT).encode()]
    found = {}
    for path in tracked_files():
        if path.is_file() and (hits := machine_paths(path.read_bytes(), forbidden)):
            found[str(path.relative_to(ROOT))] = hits
    assert found == {}


def test_the_thesis_copies_are_the_ones_their_readme_lists():
    """Every file of tests/golden/thesis is listed in its README with its sha256, and has that sum."""
    readme = (THESIS_DIR / "README.md").read_text(encoding="utf-8")
    listed = dict(re.findall(r"^\| `([^`]+)` \|.*\| `([0-9a-f]{64})` \|$", readme, re.M))
    present = {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in THESIS_DIR.iterdir() if p.name != "README.md"}
    assert present == listed
    assert {"example-1.transcript", "example-2.transcript", "appendix-1.lisp"} <= set(present)
    assert len(list(FIGURES_DIR.glob("figure-*.lisp"))) == 8
