#!/bin/sh
# Render docs/example-1-floor.png: the thesis's floor plan (Appendix I, the facts behind
# the lost Figure 5-1) with Example I's run over it, as docs/pictures.md describes.
#
# Needs hairry installed with its `draw` extra (Pillow, for the PNG):
#     pip install -e '.[draw]'
# Run from anywhere; PYTHON picks the interpreter (default: python3 on the PATH), e.g.
#     PYTHON=.venv/bin/python sh docs/example-1-floor.sh
set -e
cd "$(dirname "$0")/.."
exec "${PYTHON:-python3}" -m interpreter draw floor --example 1 docs/example-1-floor.png "$@"
