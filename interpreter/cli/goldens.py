"""The golden transcripts: the runs listed in transcripts/SCENARIOS, and their files.

`python -m interpreter.cli.goldens [NAME...]` rewrites transcripts/NAME.transcript
from the present code (every scenario without names); tests/test_transcripts.py
compares the same runs with the files.  Clock figures are masked in both.
"""

import contextlib
import io
import re
import shlex
import sys
from pathlib import Path
from typing import List, Optional, Tuple

from interpreter.lisp.paths import repo_root

# "TOTAL RUNTIME: 0.604 seconds" and --clock's "6:31:43<TAB>" stamps vary run to run.
_SECONDS = re.compile(r"^(TOTAL (?:RUNTIME|GCTIME): )[0-9.]+( seconds)$", re.M)
_STAMP = re.compile(r"^\d+:\d+:\d+\t", re.M)


def transcripts_dir() -> Path:
    """The directory of the golden files."""
    return Path(repo_root()) / "transcripts"


def mask_clock(text: str) -> str:
    """The transcript with its clock figures replaced by <clock>."""
    return _SECONDS.sub(r"\g<1><clock>\g<2>", _STAMP.sub("", text))


def scenarios() -> List[Tuple[str, List[str]]]:
    """(name, hairry arguments) for each line of transcripts/SCENARIOS."""
    out = []
    for line in (transcripts_dir() / "SCENARIOS").read_text(encoding="utf-8").splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        name, _, args = line.partition(":")
        out.append((name.strip(), shlex.split(args)))
    return out


def run_scenario(argv: List[str]) -> Tuple[int, str]:
    """Run hairry with argv from the top directory: (exit status, masked output)."""
    from interpreter.cli.main import main
    buf = io.StringIO()
    with contextlib.chdir(repo_root()), contextlib.redirect_stdout(buf):
        status = main(argv)
    return status, mask_clock(buf.getvalue())


def golden_path(name: str) -> Path:
    """The golden file of a scenario."""
    return transcripts_dir() / f"{name}.transcript"


def regenerate(names: Optional[List[str]] = None) -> int:
    """Rewrite the golden files of the named scenarios (all if none); 0 if all ran cleanly."""
    table = dict(scenarios())
    unknown = [n for n in names or [] if n not in table]
    if unknown:
        print(f"no such scenario: {', '.join(unknown)} (see transcripts/SCENARIOS)", file=sys.stderr)
        return 64
    worst = 0
    for name in names or list(table):
        status, text = run_scenario(table[name])
        golden_path(name).write_text(text, encoding="utf-8")
        print(f"{golden_path(name)}: {len(text.splitlines())} lines, exit {status}")
        worst = max(worst, status)
    return worst


if __name__ == "__main__":
    sys.exit(regenerate(sys.argv[1:]))
