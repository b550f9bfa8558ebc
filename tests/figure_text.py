"""Which drawn texts of a matplotlib figure cross its edge (the report tests' "nothing clipped" check)."""
from __future__ import annotations

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text


def texts_outside(fig: Figure) -> list[str]:
    """Every text drawn (ticks beyond the view are created, not drawn) that crosses the figure's edge."""
    drawn = []
    draw = Text.draw

    def record(self, renderer):
        draw(self, renderer)
        if self.get_visible() and self.get_text().strip():
            drawn.append((self.get_text(), self.get_window_extent(renderer)))

    Text.draw = record
    try:
        FigureCanvasAgg(fig).draw()
    finally:
        Text.draw = draw
    w, h = fig.bbox.width, fig.bbox.height
    return [text for text, e in drawn if e.x0 < -1 or e.y0 < -1 or e.x1 > w + 1 or e.y1 > h + 1]
