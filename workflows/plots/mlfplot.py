"""Shared helpers of the mlf chart scripts: atomic PNG writes and a consistent style."""
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    "figure.figsize": (7.0, 4.8),
    "figure.dpi": 110,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 8,
    "axes.titlesize": 11,
}
plt.rcParams.update(STYLE)

LINESTYLES = ["-", "--", "-.", ":"]


def _labelled_ticks(ax, which):
    """Tick labels of one axis ('x' or 'y') that are drawn inside the view limits."""
    axis = ax.xaxis if which == "x" else ax.yaxis
    lo, hi = sorted(ax.get_xlim() if which == "x" else ax.get_ylim())
    n = 0
    for minor in (False, True):
        locs = axis.get_minorticklocs() if minor else axis.get_majorticklocs()
        labels = axis.get_ticklabels(minor=minor)
        for loc, label in zip(locs, labels):
            if lo <= loc <= hi and label.get_text().strip():
                n += 1
    return n


def _ensure_three_ticks(ax):
    """A log axis spanning less than two decades gets labelled minor ticks (2 and 5 of each
    decade), so every axis carries at least three labelled ticks."""
    from matplotlib.ticker import FuncFormatter, LogLocator

    from matplotlib.ticker import FormatStrFormatter, MaxNLocator

    for which in ("x", "y"):
        scale = ax.get_xscale() if which == "x" else ax.get_yscale()
        n = _labelled_ticks(ax, which)
        if n >= 3 or n == 0:  # 0: labels hidden on purpose (shared axis, colour bar)
            continue
        if scale == "linear":  # a narrow panel: three ticks, short labels, slanted on x
            axis = ax.xaxis if which == "x" else ax.yaxis
            axis.set_major_locator(MaxNLocator(nbins=3, min_n_ticks=3))
            axis.set_major_formatter(FormatStrFormatter("%g"))
            if which == "x":
                for label in ax.get_xticklabels():
                    label.set_rotation(40)
                    label.set_horizontalalignment("right")
            continue
        if scale != "log":
            continue
        axis = ax.xaxis if which == "x" else ax.yaxis
        axis.set_major_locator(LogLocator(base=10, numticks=30))  # every decade labelled
        ax.figure.canvas.draw()
        if _labelled_ticks(ax, which) >= 3:
            continue
        axis.set_minor_locator(LogLocator(base=10, subs=(2.0, 5.0)))
        axis.set_minor_formatter(FuncFormatter(lambda v, _: f"{v:g}"))


def _data_points_display(ax):
    """Display coordinates of every plotted point (lines in data coordinates, markers, scatter, error
    bars) of `ax`."""
    import numpy as np

    pts = []
    for line in ax.get_lines():
        if line.get_transform() != ax.transData:  # reference lines (axvline, axhline) are not data
            continue
        xy = np.column_stack([np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)])
        if len(xy):
            pts.append(line.get_transform().transform(xy))
    for coll in ax.collections:
        offs = coll.get_offsets()
        if len(offs):
            pts.append(coll.get_offset_transform().transform(offs))
    if not pts:
        return np.zeros((0, 2))
    allp = np.concatenate(pts)
    return allp[np.isfinite(allp).all(axis=1)]


def _legend_on_data(fig, ax):
    """True when the legend of `ax` covers one of its plotted points."""
    leg = ax.get_legend()
    if leg is None:
        return False
    box = leg.get_window_extent(fig.canvas.get_renderer()).padded(6.0)  # a marker's half-width
    pts = _data_points_display(ax)
    return bool(((pts[:, 0] >= box.x0) & (pts[:, 0] <= box.x1) & (pts[:, 1] >= box.y0) & (pts[:, 1] <= box.y1)).any())


def legend_right(fig, ax, **kwargs):
    """One legend for the whole figure, right of the panels, from the curves of `ax`; save() widens
    the figure by the legend's width so the panels keep their size and no curve is covered."""
    handles, labels = ax.get_legend_handles_labels()
    fig._mlf_legend = fig.legend(handles, labels, loc="center right", **kwargs)
    return fig._mlf_legend


def _layout(fig):
    leg = getattr(fig, "_mlf_legend", None)
    if leg is None:
        fig.tight_layout()
        return
    fig.canvas.draw()
    lw = leg.get_window_extent(fig.canvas.get_renderer()).width / fig.dpi + 0.15
    w, h = fig.get_size_inches()
    fig.set_size_inches(w + lw, h)
    fig.tight_layout(rect=(0, 0, w / (w + lw), 1))


def _overlapping_texts(fig, ax):
    """Pairs of annotation texts of `ax` whose boxes overlap."""
    renderer = fig.canvas.get_renderer()
    texts = [t for t in ax.texts if t.get_visible() and t.get_text().strip()]
    boxes = [t.get_window_extent(renderer) for t in texts]
    bad = []
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            if boxes[i].overlaps(boxes[j]):
                bad.append((texts[i].get_text(), texts[j].get_text()))
    return bad


def check_layout(fig, path):
    """The chart rules: at least three labelled ticks per axis, legends off the data, labels that do
    not overlap. Fixes what it can (minor tick labels, legend moved outside) and reports the rest on
    stderr as "chart layout: PATH: ..." lines (docs/regenerate.py fails on them)."""
    import sys

    fig.canvas.draw()
    for ax in fig.axes:
        if not ax.get_visible() or not ax.axison:
            continue
        _ensure_three_ticks(ax)
    _layout(fig)
    fig.canvas.draw()
    for ax in fig.axes:
        if not ax.get_visible() or not ax.axison or ax.get_label() == "<colorbar>":
            continue
        for which in ("x", "y"):
            shared = ax.get_shared_y_axes() if which == "y" else ax.get_shared_x_axes()
            n = _labelled_ticks(ax, which)
            if 0 < n < 3 and not any(
                    o is not ax and _labelled_ticks(o, which) >= 3 for o in shared.get_siblings(ax)):
                print(f"chart layout: {path}: {which} axis of '{ax.get_title()}' has fewer than 3 labelled ticks",
                      file=sys.stderr)
        if _legend_on_data(fig, ax):
            print(f"chart layout: {path}: the legend of '{ax.get_title()}' covers data", file=sys.stderr)
        for a, b in _overlapping_texts(fig, ax):
            print(f"chart layout: {path}: labels '{a}' and '{b}' overlap in '{ax.get_title()}'", file=sys.stderr)


def save(fig, path):
    """Write the figure to a temporary name, then rename: no truncated PNG ever looks finished.
    The layout is checked first (check_layout)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp.png")
    check_layout(fig, path)
    fig.savefig(tmp)
    plt.close(fig)
    os.replace(tmp, path)
    print(path)


def style_for(index):
    """Distinct colour and line style for the index-th curve (laws that coincide stay visible)."""
    cmap = plt.get_cmap("tab10")
    return {"color": cmap(index % 10), "linestyle": LINESTYLES[index % len(LINESTYLES)]}


def read_csv_columns(path):
    """{column: numpy array} of the numeric columns of a CSV file with a header; None if the file
    is missing or has no rows (text columns such as an array kind are left out)."""
    import numpy as np

    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    cols = {}
    for key in rows[0]:
        try:
            cols[key] = np.array([float(r[key]) for r in rows])
        except (TypeError, ValueError):
            pass
    return cols
