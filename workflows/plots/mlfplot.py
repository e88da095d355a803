"""Shared helpers of the mlf chart scripts: atomic PNG writes and a consistent style."""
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


def save(fig, path):
    """Write the figure to a temporary name, then rename: no truncated PNG ever looks finished."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp.png")
    fig.tight_layout()
    fig.savefig(tmp)
    plt.close(fig)
    os.replace(tmp, path)
    print(path)


def style_for(index):
    """Distinct colour and line style for the index-th curve (laws that coincide stay visible)."""
    cmap = plt.get_cmap("tab10")
    return {"color": cmap(index % 10), "linestyle": LINESTYLES[index % len(LINESTYLES)]}
