"""A tiny drawing canvas written out as SVG (standard library) or PNG (Pillow, if installed).

A `Canvas` collects primitives in drawing order -- rectangles, lines, polylines,
polygons, circles, arcs and text -- each with a style, inside optional groups that
carry attributes (class, data-*) for the SVG only.  `svg()` writes them as an SVG
document with xml.sax.saxutils escaping; `png(path)` rasterizes the same
primitives with Pillow's ImageDraw (dashes and arrowheads are computed here, so
both outputs look alike).  Coordinates are in pixels, y downwards; an arc's angles
are degrees clockwise from the +x axis, as Pillow takes them.
"""

import math
import os
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple
from xml.sax.saxutils import escape, quoteattr

Point = Tuple[float, float]

FONT = "DejaVu Sans, Verdana, Arial, sans-serif"
MONO = "DejaVu Sans Mono, Menlo, Consolas, monospace"


class Prim:
    """One primitive: its kind, geometry, style and the group path it sits in."""

    __slots__ = ("kind", "geom", "style", "text", "group")

    def __init__(self, kind: str, geom: tuple, style: Dict[str, Any], text: str = "", group: int = -1):
        self.kind, self.geom, self.style, self.text, self.group = kind, geom, style, text, group


class Canvas:
    """Primitives to be written as SVG or PNG; `width` x `height` pixels."""

    def __init__(self, width: float, height: float, background: str = "#ffffff", title: str = "") -> None:
        self.width, self.height, self.background, self.title = width, height, background, title
        self.prims: List[Prim] = []
        self.groups: List[Tuple[int, Dict[str, str]]] = []  # (parent, attributes)
        self._open: List[int] = []

    # -- groups (SVG only) ---------------------------------------------------

    def begin(self, **attrs: Any) -> None:
        """Open a group; attributes named with _ become -, e.g. data_frame -> data-frame; class_ -> class."""
        parent = self._open[-1] if self._open else -1
        self.groups.append((parent, {_attr_name(k): str(v) for k, v in attrs.items() if v is not None}))
        self._open.append(len(self.groups) - 1)

    def end(self) -> None:
        """Close the innermost open group."""
        self._open.pop()

    def _add(self, kind: str, geom: tuple, style: Dict[str, Any], text: str = "") -> None:
        self.prims.append(Prim(kind, geom, style, text, self._open[-1] if self._open else -1))

    # -- primitives ----------------------------------------------------------

    def rect(self, x: float, y: float, w: float, h: float, fill: Optional[str] = None, stroke: Optional[str] = "#000",
             width: float = 1, dash: Optional[Sequence[float]] = None, rx: float = 0, **extra: Any) -> None:
        """A rectangle with its top-left corner at (x, y)."""
        self._add("rect", (x, y, w, h), dict(fill=fill, stroke=stroke, width=width, dash=dash, rx=rx, **extra))

    def line(self, x1: float, y1: float, x2: float, y2: float, stroke: str = "#000", width: float = 1,
             dash: Optional[Sequence[float]] = None, **extra: Any) -> None:
        """A straight line."""
        self._add("polyline", ((x1, y1), (x2, y2)), dict(stroke=stroke, width=width, dash=dash, **extra))

    def polyline(self, points: Iterable[Point], stroke: str = "#000", width: float = 1,
                 dash: Optional[Sequence[float]] = None, **extra: Any) -> None:
        """An open polyline."""
        self._add("polyline", tuple(points), dict(stroke=stroke, width=width, dash=dash, **extra))

    def polygon(self, points: Iterable[Point], fill: Optional[str] = "#000", stroke: Optional[str] = None,
                width: float = 1, **extra: Any) -> None:
        """A closed, filled polygon."""
        self._add("polygon", tuple(points), dict(fill=fill, stroke=stroke, width=width, **extra))

    def circle(self, cx: float, cy: float, r: float, fill: Optional[str] = None, stroke: Optional[str] = "#000",
               width: float = 1, dash: Optional[Sequence[float]] = None, **extra: Any) -> None:
        """A circle."""
        self._add("circle", (cx, cy, r), dict(fill=fill, stroke=stroke, width=width, dash=dash, **extra))

    def arc(self, cx: float, cy: float, r: float, start: float, end: float, stroke: str = "#000",
            width: float = 1, dash: Optional[Sequence[float]] = None, **extra: Any) -> None:
        """An arc of the circle at (cx, cy), from angle `start` clockwise to `end` (degrees)."""
        self._add("arc", (cx, cy, r, start, end), dict(stroke=stroke, width=width, dash=dash, **extra))

    def text(self, x: float, y: float, text: str, size: float = 11, fill: str = "#000", anchor: str = "start",
             bold: bool = False, mono: bool = False, halo: bool = False, **extra: Any) -> None:
        """Text with its baseline at y; anchor start, middle or end; halo puts a white outline behind it."""
        self._add("text", (x, y), dict(size=size, fill=fill, anchor=anchor, bold=bold, mono=mono, halo=halo, **extra),
                  text)

    def arrow(self, tip: Point, tail: Point, size: float = 8, fill: str = "#000") -> None:
        """An arrowhead at `tip`, pointing away from `tail`."""
        self.polygon(arrowhead(tip, tail, size), fill=fill)

    # -- output ----------------------------------------------------------------

    def svg(self) -> str:
        """The SVG document."""
        out = [f'<?xml version="1.0" encoding="UTF-8"?>\n'
               f'<svg xmlns="http://www.w3.org/2000/svg" width="{_n(self.width)}" height="{_n(self.height)}" '
               f'viewBox="0 0 {_n(self.width)} {_n(self.height)}" font-family={quoteattr(FONT)}>']
        if self.title:
            out.append(f"<title>{escape(self.title)}</title>")
        out.append(f'<rect x="0" y="0" width="{_n(self.width)}" height="{_n(self.height)}" fill="{self.background}"/>')
        # Groups are written as nested <g>: open and close them as the primitives' groups change.
        stack: List[int] = []
        for p in self.prims:
            chain = self._chain(p.group)
            while stack and (len(stack) > len(chain) or stack[-1] != chain[len(stack) - 1]):
                stack.pop()
                out.append("</g>")
            for g in chain[len(stack):]:
                attrs = "".join(f" {k}={quoteattr(v)}" for k, v in self.groups[g][1].items())
                out.append(f"<g{attrs}>")
                stack.append(g)
            out.append(_svg_prim(p))
        out.extend("</g>" for _ in stack)
        out.append("</svg>\n")
        return "\n".join(out)

    def _chain(self, g: int) -> List[int]:
        """The groups from the outermost to `g`."""
        chain = []
        while g != -1:
            chain.append(g)
            g = self.groups[g][0]
        return chain[::-1]

    def png(self, path: str, scale: float = 1.5) -> None:
        """Rasterize with Pillow (`pip install pillow`, the `draw` extra) and save a PNG."""
        try:
            from PIL import Image, ImageDraw
        except ImportError:
            raise RuntimeError("writing a PNG needs Pillow: pip install 'hairry[draw]' (or pip install pillow)")
        w, h = int(math.ceil(self.width * scale)), int(math.ceil(self.height * scale))
        img = Image.new("RGB", (w, h), self.background)
        d = ImageDraw.Draw(img)
        fonts: Dict[tuple, Any] = {}
        for p in self.prims:
            _png_prim(d, p, scale, fonts)
        img.save(path, "PNG", optimize=True)

    def save(self, path: str, scale: float = 1.5) -> None:
        """Write an SVG, or a PNG when `path` ends in .png."""
        if path.lower().endswith(".png"):
            self.png(path, scale)
        else:
            with open(path, "w", encoding="utf-8") as f:
                f.write(self.svg())


# ---------------------------------------------------------------------------
# Geometry shared by both outputs
# ---------------------------------------------------------------------------


def arrowhead(tip: Point, tail: Point, size: float = 8) -> List[Point]:
    """The triangle of an arrowhead at `tip` on the line from `tail`."""
    dx, dy = tip[0] - tail[0], tip[1] - tail[1]
    n = math.hypot(dx, dy) or 1.0
    ux, uy = dx / n, dy / n
    bx, by = tip[0] - ux * size, tip[1] - uy * size
    return [tip, (bx - uy * size * 0.45, by + ux * size * 0.45), (bx + uy * size * 0.45, by - ux * size * 0.45)]


def arc_points(cx: float, cy: float, r: float, start: float, end: float, step: float = 6) -> List[Point]:
    """Points along an arc (degrees clockwise on screen)."""
    n = max(2, int(abs(end - start) / step) + 1)
    return [(cx + r * math.cos(math.radians(start + (end - start) * i / (n - 1))),
             cy + r * math.sin(math.radians(start + (end - start) * i / (n - 1)))) for i in range(n)]


def dashed(points: Sequence[Point], dash: Sequence[float]) -> List[List[Point]]:
    """The pieces of a polyline drawn with the dash pattern (on, off, on, off, ...)."""
    pieces: List[List[Point]] = []
    pattern = list(dash) if len(dash) % 2 == 0 else list(dash) * 2
    k, left, on = 0, pattern[0], True
    cur: List[Point] = [points[0]]
    for (x1, y1), (x2, y2) in zip(points, points[1:]):
        seg = math.hypot(x2 - x1, y2 - y1)
        pos = 0.0
        while seg - pos > left:
            pos += left
            t = pos / seg
            pt = (x1 + (x2 - x1) * t, y1 + (y2 - y1) * t)
            if on:
                cur.append(pt)
                pieces.append(cur)
            cur = [pt]
            on = not on
            k = (k + 1) % len(pattern)
            left = pattern[k]
        left -= seg - pos
        if on:
            cur.append((x2, y2))
        else:
            cur = [(x2, y2)]
    if on and len(cur) > 1:
        pieces.append(cur)
    return pieces


# ---------------------------------------------------------------------------
# SVG
# ---------------------------------------------------------------------------


def _attr_name(k: str) -> str:
    return k.rstrip("_").replace("_", "-")


def _n(x: float) -> str:
    """A number, short."""
    return f"{x:.1f}".rstrip("0").rstrip(".") if isinstance(x, float) else str(x)


def _stroke_attrs(s: Dict[str, Any]) -> str:
    out = ""
    if s.get("stroke"):
        out += f' stroke="{s["stroke"]}" stroke-width="{_n(float(s.get("width", 1)))}"'
        if s.get("dash"):
            out += f' stroke-dasharray="{" ".join(_n(float(x)) for x in s["dash"])}"'
    else:
        out += ' stroke="none"'
    return out


def _extra(s: Dict[str, Any]) -> str:
    """Extra attributes given to a primitive (class_, data_*) for the SVG."""
    known = {"fill", "stroke", "width", "dash", "rx", "size", "anchor", "bold", "mono", "halo"}
    return "".join(f" {_attr_name(k)}={quoteattr(str(v))}" for k, v in s.items() if k not in known and v is not None)


def _pts(points: Iterable[Point]) -> str:
    return " ".join(f"{_n(float(x))},{_n(float(y))}" for x, y in points)


def _svg_prim(p: Prim) -> str:
    s = p.style
    if p.kind == "rect":
        x, y, w, h = p.geom
        rx = f' rx="{_n(float(s["rx"]))}"' if s.get("rx") else ""
        return (f'<rect x="{_n(float(x))}" y="{_n(float(y))}" width="{_n(float(w))}" height="{_n(float(h))}"{rx} '
                f'fill="{s.get("fill") or "none"}"{_stroke_attrs(s)}{_extra(s)}/>')
    if p.kind == "polyline":
        return f'<polyline points="{_pts(p.geom)}" fill="none"{_stroke_attrs(s)}{_extra(s)}/>'
    if p.kind == "polygon":
        return f'<polygon points="{_pts(p.geom)}" fill="{s.get("fill") or "none"}"{_stroke_attrs(s)}{_extra(s)}/>'
    if p.kind == "circle":
        cx, cy, r = p.geom
        return (f'<circle cx="{_n(float(cx))}" cy="{_n(float(cy))}" r="{_n(float(r))}" '
                f'fill="{s.get("fill") or "none"}"{_stroke_attrs(s)}{_extra(s)}/>')
    if p.kind == "arc":
        cx, cy, r, a, b = p.geom
        x1, y1 = cx + r * math.cos(math.radians(a)), cy + r * math.sin(math.radians(a))
        x2, y2 = cx + r * math.cos(math.radians(b)), cy + r * math.sin(math.radians(b))
        large = 1 if abs(b - a) > 180 else 0
        sweep = 1 if b > a else 0
        return (f'<path d="M {_n(x1)} {_n(y1)} A {_n(float(r))} {_n(float(r))} 0 {large} {sweep} {_n(x2)} {_n(y2)}" '
                f'fill="none"{_stroke_attrs(s)}{_extra(s)}/>')
    if p.kind == "text":
        x, y = p.geom
        attrs = f'x="{_n(float(x))}" y="{_n(float(y))}" font-size="{_n(float(s["size"]))}" fill="{s["fill"]}"'
        if s["anchor"] != "start":
            attrs += f' text-anchor="{s["anchor"]}"'
        if s["bold"]:
            attrs += ' font-weight="bold"'
        if s["mono"]:
            attrs += f" font-family={quoteattr(MONO)}"
        if s["halo"]:
            attrs += ' stroke="#ffffff" stroke-width="3" stroke-linejoin="round" paint-order="stroke"'
        return f"<text {attrs}{_extra(s)}>{escape(p.text)}</text>"
    raise ValueError(p.kind)


# ---------------------------------------------------------------------------
# PNG (Pillow)
# ---------------------------------------------------------------------------

_FONT_FILES = {
    (False, False): ("DejaVuSans.ttf",), (True, False): ("DejaVuSans-Bold.ttf",),
    (False, True): ("DejaVuSansMono.ttf",), (True, True): ("DejaVuSansMono-Bold.ttf",),
}
_FONT_DIRS = ("/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/dejavu", "/usr/share/fonts/TTF",
              "/Library/Fonts", "C:/Windows/Fonts")


def _font(fonts: Dict[tuple, Any], size: float, bold: bool, mono: bool) -> Any:
    """A TrueType font of the size: DejaVu if the system has it, else Pillow's own."""
    from PIL import ImageFont
    key = (round(size), bold, mono)
    if key not in fonts:
        font = None
        for d in _FONT_DIRS:
            for name in _FONT_FILES[(bold, mono)]:
                path = os.path.join(d, name)
                if os.path.exists(path):
                    font = ImageFont.truetype(path, key[0])
                    break
            if font:
                break
        fonts[key] = font or ImageFont.load_default(key[0])
    return fonts[key]


def _png_prim(d: Any, p: Prim, k: float, fonts: Dict[tuple, Any]) -> None:
    s = p.style
    width = max(1, round(float(s.get("width", 1)) * k))

    def lines(points: Sequence[Point]) -> None:
        pts = [(x * k, y * k) for x, y in points]
        if s.get("dash"):
            for piece in dashed(pts, [x * k for x in s["dash"]]):
                d.line(piece, fill=s["stroke"], width=width)
        else:
            d.line(pts, fill=s["stroke"], width=width, joint="curve")

    if p.kind == "rect":
        x, y, w, h = p.geom
        box = [x * k, y * k, (x + w) * k, (y + h) * k]
        if s.get("fill"):
            d.rounded_rectangle(box, radius=s.get("rx", 0) * k, fill=s["fill"])
        if s.get("stroke"):
            if s.get("dash"):
                lines([(x, y), (x + w, y), (x + w, y + h), (x, y + h), (x, y)])
            else:
                d.rounded_rectangle(box, radius=s.get("rx", 0) * k, outline=s["stroke"], width=width)
    elif p.kind == "polyline":
        lines(p.geom)
    elif p.kind == "polygon":
        pts = [(x * k, y * k) for x, y in p.geom]
        d.polygon(pts, fill=s.get("fill"), outline=s.get("stroke"))
    elif p.kind == "circle":
        cx, cy, r = p.geom
        box = [(cx - r) * k, (cy - r) * k, (cx + r) * k, (cy + r) * k]
        if s.get("dash") and s.get("stroke"):
            if s.get("fill"):
                d.ellipse(box, fill=s["fill"])
            lines(arc_points(cx, cy, r, 0, 360))
        else:
            d.ellipse(box, fill=s.get("fill"), outline=s.get("stroke"), width=width if s.get("stroke") else 0)
    elif p.kind == "arc":
        lines(arc_points(*p.geom))
    elif p.kind == "text":
        x, y = p.geom
        font = _font(fonts, s["size"] * k, s["bold"], s["mono"])
        anchor = {"start": "ls", "middle": "ms", "end": "rs"}[s["anchor"]]
        halo = dict(stroke_width=max(1, round(1.5 * k)), stroke_fill="#ffffff") if s["halo"] else {}
        d.text((x * k, y * k), p.text, fill=s["fill"], font=font, anchor=anchor, **halo)
