"""Where the tests find the thesis's cleaned files: tests/golden/thesis and tests/golden/figures, in the repository."""

from pathlib import Path

GOLDEN = Path(__file__).resolve().parent / "golden"
THESIS_DIR = GOLDEN / "thesis"      # the cleaned transcripts of Examples I and II, Appendix I
FIGURES_DIR = GOLDEN / "figures"    # the cleaned plan outlines of the thesis's figures
