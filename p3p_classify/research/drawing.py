"""3D pictures of a P3P scene with matplotlib (the ``plot`` extra): for the notebooks and for people.

Pictures only: every number drawn is a float copy of an exact value computed elsewhere, and
nothing here decides anything.  The pieces are

* :func:`axes3d`: a new figure with one 3D axes;
* :func:`draw_scene`: the triangle A, B, C (and D), camera centres and their rays;
* :func:`draw_poses`: the camera centre of every pose that sees the same image;
* :func:`draw_cylinder`: the danger cylinder over the circumcircle of A, B, C;
* :func:`camera_centre`: O = -R^T t for a pose ``x_cam = R X_world + t``.

>>> fig, ax = axes3d()
>>> ax = draw_scene(ax, [[0, 0, 0], [2, 0, 0], [0, 2, 0]], centres=[[0.5, 0.5, 2]])
>>> [label.get_text().strip() for label in ax.texts]
['A', 'B', 'C', 'O']
"""
from __future__ import annotations

__all__ = ["axes3d", "draw_scene", "draw_poses", "draw_cylinder", "camera_centre", "to_floats", "COLOURS"]

NAMES = "ABCD"
COLOURS = ("tab:red", "tab:blue", "tab:green", "tab:orange", "tab:purple", "tab:brown")


def _pyplot():
    try:
        import matplotlib.pyplot as plt     # headless, matplotlib picks Agg itself; notebooks use inline
    except ImportError:
        raise ImportError("drawing needs matplotlib: pip install 'p3p_classify[plot]'") from None
    return plt


def to_floats(points) -> list:
    """Rows of exact numbers (fmpq, int, str 'n/d', arb balls) as lists of floats, for drawing."""
    out = []
    for row in points:
        vals = []
        for v in row:
            if hasattr(v, "mid") and callable(v.mid):   # an arb ball: its midpoint
                v = v.mid()
            if isinstance(v, str):
                num, _, den = v.partition("/")
                vals.append(int(num) / int(den) if den else float(num))
            else:
                vals.append(float(v))
        out.append(vals)
    return out


def camera_centre(R, t) -> list:
    """The camera centre O = -R^T t in world coordinates (floats), for ``x_cam = R X_world + t``."""
    (Rf,), (tf,) = [to_floats(R)], [to_floats([t])[0]]
    return [-sum(Rf[i][j] * tf[i] for i in range(3)) for j in range(3)]


def axes3d(figsize=(6, 5), title: str | None = None):
    """(figure, 3D axes), with equal-looking axes and an optional title."""
    plt = _pyplot()
    fig = plt.figure(figsize=figsize)
    ax = fig.add_subplot(projection="3d")
    if title:
        ax.set_title(title)
    ax.set_xlabel("X")
    ax.set_ylabel("Y")
    ax.set_zlabel("Z")
    return fig, ax


def draw_scene(ax, world, centres=(), *, rays: bool = True, labels=None, colours=COLOURS, triangle_colour="black"):
    """Draw the triangle A, B, C (D as a separate point), each camera centre, and its rays.

    ``world``: 3 or 4 points; ``centres``: camera centres (each drawn with its rays to every
    world point, in its own colour); ``labels``: one name per centre (default O, O1, O2, ...).
    Returns the axes.
    """
    W = to_floats(world)
    tri = W[:3] + W[:1]
    ax.plot(*zip(*tri), color=triangle_colour, lw=2)
    ax.plot_trisurf(*zip(*W[:3]), color="lightgrey", alpha=0.4)
    for name, P in zip(NAMES, W):
        ax.scatter(*P, color=triangle_colour if name != "D" else "tab:gray", s=25)
        ax.text(*P, " " + name, fontsize=11)
    centres = to_floats(centres)
    if labels is None:
        labels = ["O"] if len(centres) == 1 else [f"O{i + 1}" for i in range(len(centres))]
    for k, (O, label) in enumerate(zip(centres, labels)):
        colour = colours[k % len(colours)]
        ax.scatter(*O, color=colour, s=40, marker="o")
        ax.text(*O, " " + label, color=colour, fontsize=11)
        if rays:
            for P in W:
                ax.plot(*zip(O, P), color=colour, lw=1, alpha=0.8)
    _equal_aspect(ax, W + centres)
    return ax


def draw_poses(ax, world, poses, selected=None, *, rays: bool = True):
    """Draw the scene and the camera centre of every pose (objects with ``.R`` and ``.t``).

    The pose at index ``selected`` (the one a fourth point confirms) is labelled with a star.
    """
    centres = [camera_centre(pose.R, pose.t) for pose in poses]
    labels = [f"pose {i}" + (" *" if i == selected else "") for i in range(len(poses))]
    return draw_scene(ax, world, centres, rays=rays, labels=labels)


def draw_cylinder(ax, world, z_range=None, *, n: int = 48, colour="tab:purple", alpha: float = 0.15):
    """Draw the danger cylinder: the circumcircle of A, B, C swept along the normal of their plane.

    ``z_range`` = (lo, hi) is the extent along the unit normal (default: the size of the triangle
    on either side).  Returns the axes.
    """
    import numpy as np
    A, B, C = (np.array(P, dtype=float) for P in to_floats(world[:3]))
    centre, radius, e1, e2, normal = _circle(A, B, C)
    lo, hi = z_range if z_range is not None else (-radius, radius)
    theta = np.linspace(0, 2 * np.pi, n)
    ring = centre[:, None] + radius * (np.outer(e1, np.cos(theta)) + np.outer(e2, np.sin(theta)))
    heights = np.linspace(lo, hi, 2)
    X, Y, Z = (np.array([ring[k] + h * normal[k] for h in heights]) for k in range(3))
    ax.plot_surface(X, Y, Z, color=colour, alpha=alpha, linewidth=0)
    ax.plot(*ring, color=colour, lw=1.5)
    return ax


def _circle(A, B, C):
    """Centre, radius, an orthonormal basis (e1, e2) of the plane, and the unit normal (floats)."""
    import numpy as np
    u, w = B - A, C - A
    normal = np.cross(u, w)
    # the circumcentre of a triangle, in vector form
    centre = A + (np.dot(w, w) * np.cross(normal, u) + np.dot(u, u) * np.cross(w, normal)) / (2 * np.dot(normal, normal))
    normal = normal / np.linalg.norm(normal)
    radius = float(np.linalg.norm(A - centre))
    e1 = (A - centre) / radius
    return centre, radius, e1, np.cross(normal, e1), normal


def _equal_aspect(ax, points):
    """Make the three axes span equal lengths, so angles look right."""
    xs, ys, zs = zip(*points)
    mids = [(max(v) + min(v)) / 2 for v in (xs, ys, zs)]
    half = max(max(v) - min(v) for v in (xs, ys, zs)) / 2 or 1.0
    ax.set_xlim(mids[0] - half, mids[0] + half)
    ax.set_ylim(mids[1] - half, mids[1] + half)
    ax.set_zlim(mids[2] - half, mids[2] + half)
