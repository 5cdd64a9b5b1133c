"""Pictures of floor plans, runs and plans: `hairry draw floor` and `hairry draw plan`.

floor.py lays a floor plan out on a grid and draws it (with a run's moves);
plantree.py draws a plan outline as a tree and prints it as an indented text tree;
svg.py is the canvas both draw on, written as SVG (standard library) or PNG (Pillow).
"""

from interpreter.draw.floor import Floor, RunTrace, grid_layout, render_floor
from interpreter.draw.plantree import frame_goals, parse_outline, plan_tree_text, render_plans
from interpreter.draw.svg import Canvas

__all__ = ["Canvas", "Floor", "RunTrace", "frame_goals", "grid_layout", "parse_outline", "plan_tree_text",
           "render_floor", "render_plans"]
