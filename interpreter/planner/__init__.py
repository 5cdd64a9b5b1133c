"""The planning system (chapters 6 to 8 of the thesis), written in Hy."""

import hy  # noqa: F401  -- registers the importer for the .hy modules beside this file
