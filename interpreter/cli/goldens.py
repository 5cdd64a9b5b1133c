"""The golden transcripts: the runs listed in transcripts/SCENARIOS, and their files.

`python -m interpreter.cli.goldens [NAME...]` rewrites transcripts/NAME.transcript
from the present code (every scenario without names); tests/test_transcripts.py
compares the same runs with the files.  Clock figures are masked in both.

The documentation's excerpts are goldens too: in a Markdown file, a line
`<!-- output: COMMAND -->` right before a fenced block says the block is what the
shell COMMAND prints, run from the top directory with this Python's `hairry` first
on PATH (a block's first line `$ ...`, the command as the reader sees it, is kept).
`python -m interpreter.cli.goldens docs/walkthrough.md` rewrites such blocks;
tests/test_doc_excerpts.py compares them.
"""

import contextlib
import io
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path
from typing import Dict, List, Optional, Tuple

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


_EXCERPT = re.compile(r"^<!-- output: (.+?) -->\n```[^\n]*\n(.*?)^```$", re.M | re.S)


def excerpts(text: str) -> List[Tuple[str, int, int]]:
    """(command, start, end) of each marked block of a Markdown text: text[start:end] is its body."""
    found = []
    for m in _EXCERPT.finditer(text):
        start = m.start(2)
        if m.group(2).startswith("$ "):  # the command as shown stays above the output
            start = text.index("\n", start) + 1
        found.append((m.group(1), start, m.end(2)))
    return found


def run_shell(command: str, stdin: str = "") -> str:
    """What a shell command prints from the top directory, this Python's scripts first on PATH."""
    env = dict(os.environ, PATH=os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", ""))
    p = subprocess.run(["sh", "-c", command], input=stdin, capture_output=True, text=True,
                       cwd=repo_root(), env=env)
    if p.returncode:
        raise RuntimeError(f"{command!r} ended with status {p.returncode}: {p.stderr[-2000:]}")
    return mask_clock(p.stdout)


def excerpt_output(command: str, runs: Dict[str, str]) -> str:
    """What a shell COMMAND prints (newline-ended); its stages up to the last `hairry` one run once per RUNS."""
    # Several excerpts are parts of one session: the run is shared, only the filters differ.
    stages = command.split(" | ")
    last = max((i for i, s in enumerate(stages) if s.split()[:1] == ["hairry"]), default=len(stages) - 1)
    producer, filters = " | ".join(stages[:last + 1]), " | ".join(stages[last + 1:])
    if producer not in runs:
        runs[producer] = run_shell(producer)
    out = run_shell(filters, runs[producer]) if filters else runs[producer]
    return out if out.endswith("\n") else out + "\n"


def regenerate_doc(path: str) -> int:
    """Rewrite the marked excerpts of a Markdown file from the present code."""
    text = Path(path).read_text(encoding="utf-8")
    runs: Dict[str, str] = {}
    pieces, at, marked = [], 0, excerpts(text)
    for command, start, end in marked:
        pieces += [text[at:start], excerpt_output(command, runs)]
        at = end
    new = "".join(pieces) + text[at:]
    Path(path).write_text(new, encoding="utf-8")
    print(f"{path}: {len(marked)} excerpts, {'unchanged' if new == text else 'rewritten'}")
    return 0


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


def main(argv: List[str]) -> int:
    """Regenerate the named scenarios and Markdown pages (every scenario if none is named)."""
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__.strip())
        return 0
    docs = [a for a in argv if a.endswith(".md")]
    missing = [d for d in docs if not Path(d).is_file()]
    if missing:
        print(f"no such page: {', '.join(missing)}", file=sys.stderr)
        return 66
    scenario_names = [a for a in argv if not a.endswith(".md")]
    status = max([regenerate_doc(d) for d in docs], default=0)
    if scenario_names or not docs:
        status = max(status, regenerate(scenario_names))
    return status


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BrokenPipeError:
        # The reader of our output has gone (`goldens --help | head`): nothing is wrong.
        from interpreter.cli.main import drop_stdout
        drop_stdout()
        sys.exit(0)
