"""A small SVG line plot of measured times, written by hand so bench/compare
needs no plotting package. Only the numbers given are drawn; a run that
timed out is a hollow marker on the timeout line.

Used by bench/compare (Python 3.11+, stdlib only).
"""

import math
from xml.sax.saxutils import escape

WIDTH, HEIGHT = 780, 440
LEFT, RIGHT, TOP, BOTTOM = 70, 250, 40, 56
COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"]


def _decades(lo, hi):
    return list(range(math.floor(math.log10(lo)), math.ceil(math.log10(hi)) + 1))


def _seconds_label(exponent):
    value = 10.0 ** exponent
    if value >= 1:
        return f"{value:g} s"
    if value >= 1e-3:
        return f"{value * 1e3:g} ms"
    return f"{value * 1e6:g} µs"


def line_plot(path, title, x_label, series, log_x=False, timeout=None, reference_slope=None,
              y_label="time per process (median, log scale)"):
    """series: [(name, [(x, seconds or None for a timeout)])]. Writes `path`."""
    points = [(x, y) for _, data in series for x, y in data]
    xs = [x for x, _ in points]
    ys = [y for _, y in points if y is not None] + ([timeout] if timeout else [])
    if not xs or not ys:
        raise ValueError("nothing to plot")
    y_decades = _decades(min(ys), max(ys))
    y_lo, y_hi = y_decades[0], y_decades[-1] if y_decades[-1] > y_decades[0] else y_decades[0] + 1
    fx = (lambda x: math.log10(x)) if log_x else (lambda x: float(x))
    x_lo, x_hi = fx(min(xs)), fx(max(xs))
    if x_hi == x_lo:
        x_hi = x_lo + 1
    plot_w, plot_h = WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM

    def px(x):
        return LEFT + (fx(x) - x_lo) / (x_hi - x_lo) * plot_w

    def py(seconds):
        return TOP + (y_hi - math.log10(seconds)) / (y_hi - y_lo) * plot_h

    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
        f'viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif" font-size="12">',
        f'<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>',
        f'<text x="{LEFT}" y="22" font-size="14" font-weight="bold">{escape(title)}</text>',
    ]
    for e in range(y_lo, y_hi + 1):
        y = TOP + (y_hi - e) / (y_hi - y_lo) * plot_h
        out.append(f'<line x1="{LEFT}" y1="{y:.1f}" x2="{LEFT + plot_w}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{LEFT - 6}" y="{y + 4:.1f}" text-anchor="end">{_seconds_label(e)}</text>')
    x_ticks = sorted(set(xs))
    if log_x:
        x_ticks = [10**e for e in range(math.floor(x_lo), math.ceil(x_hi) + 1)]
    for x in x_ticks:
        out.append(f'<line x1="{px(x):.1f}" y1="{TOP}" x2="{px(x):.1f}" y2="{TOP + plot_h}" stroke="#eee"/>')
        label = f"10^{round(math.log10(x))}" if log_x else f"{x:g}"
        out.append(f'<text x="{px(x):.1f}" y="{TOP + plot_h + 16}" text-anchor="middle">{label}</text>')
    out.append(f'<rect x="{LEFT}" y="{TOP}" width="{plot_w}" height="{plot_h}" fill="none" stroke="#444"/>')
    out.append(f'<text x="{LEFT + plot_w / 2}" y="{HEIGHT - 14}" text-anchor="middle">{escape(x_label)}</text>')
    out.append(f'<text transform="translate(16 {TOP + plot_h / 2}) rotate(-90)" text-anchor="middle">'
               f'{escape(y_label)}</text>')
    if timeout:
        y = py(timeout)
        out.append(f'<line x1="{LEFT}" y1="{y:.1f}" x2="{LEFT + plot_w}" y2="{y:.1f}" '
                   'stroke="#999" stroke-dasharray="4 3"/>')
        out.append(f'<text x="{LEFT + 4}" y="{y - 4:.1f}" fill="#666">timeout ({timeout:g} s)</text>')
    if reference_slope is not None and series:
        # A line of the given log-log slope through the last point of the
        # first series, cut off at the bottom of the plot.
        data = [(x, y) for x, y in series[0][1] if y is not None]
        if data:
            x1, y1 = data[-1]
            x0 = min(x for x, _ in data)
            if y1 * (x0 / x1) ** reference_slope < 10.0**y_lo:
                x0 = x1 * (10.0**y_lo / y1) ** (1 / reference_slope)
            y0 = y1 * (x0 / x1) ** reference_slope
            out.append(f'<line x1="{px(x0):.1f}" y1="{py(y0):.1f}" x2="{px(x1):.1f}" y2="{py(y1):.1f}" '
                       'stroke="#999" stroke-dasharray="2 3"/>')
            xm, ym = math.sqrt(x0 * x1) if log_x else (x0 + x1) / 2, math.sqrt(y0 * y1)
            out.append(f'<text x="{px(xm) + 6:.1f}" y="{py(ym) + 14:.1f}" fill="#666">'
                       f'slope {reference_slope:g} (proportional to n)</text>')
    for index, (name, data) in enumerate(series):
        color = COLORS[index % len(COLORS)]
        measured = [(x, y) for x, y in data if y is not None]
        if len(measured) > 1:
            path_points = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in measured)
            out.append(f'<polyline points="{path_points}" fill="none" stroke="{color}" stroke-width="2"/>')
        for x, y in measured:
            out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3.5" fill="{color}"/>')
        for x, y in data:
            if y is None and timeout:
                out.append(f'<circle cx="{px(x):.1f}" cy="{py(timeout):.1f}" r="4.5" fill="white" '
                           f'stroke="{color}" stroke-width="2"/>')
        legend_y = TOP + 14 + 20 * index
        out.append(f'<line x1="{LEFT + plot_w + 14}" y1="{legend_y - 4}" x2="{LEFT + plot_w + 34}" '
                   f'y2="{legend_y - 4}" stroke="{color}" stroke-width="2"/>')
        out.append(f'<text x="{LEFT + plot_w + 40}" y="{legend_y}">{escape(name)}</text>')
    out.append("</svg>")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")
