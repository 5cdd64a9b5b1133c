"""Where the thesis's shared files are: ../shared/thesis beside the clone (as CI lays it), else /work/shared."""

from pathlib import Path

_CANDIDATES = [Path(__file__).resolve().parents[2] / "shared" / "thesis", Path("/work/shared/thesis")]

THESIS_DIR = next((p for p in _CANDIDATES if p.is_dir()), _CANDIDATES[-1])
