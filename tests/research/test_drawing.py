"""Pictures of a scene: the drawn points are the exact scene's points (as floats), poses land on their centres."""
import random

import pytest
from flint import fmpq

pytest.importorskip("matplotlib", reason="the plot extra (matplotlib) is not installed")

from p3p_classify import scene, solve_scene  # noqa: E402
from p3p_classify.geometry.generator import generate  # noqa: E402
from p3p_classify.research.drawing import (axes3d, camera_centre, draw_cylinder, draw_poses, draw_scene,  # noqa: E402
                                           to_floats)


def test_to_floats_reads_exact_numbers():
    assert to_floats([[fmpq(1, 4), "3/8", 2], ["-5", 0.5, fmpq(-7)]]) == [[0.25, 0.375, 2.0], [-5.0, 0.5, -7.0]]


def test_camera_centre_inverts_the_pose():
    # a quarter turn about z, and t; O = -R^T t
    R = ((0, -1, 0), (1, 0, 0), (0, 0, 1))
    t = (1, 2, 3)
    O = camera_centre(R, t)
    assert O == [-2.0, 1.0, -3.0]
    assert [sum(R[i][j] * O[j] for j in range(3)) + t[i] for i in range(3)] == [0, 0, 0]   # O maps to the origin


def test_scene_picture_has_triangle_centres_and_rays():
    world = [[0, 0, 0], [2, 0, 0], [0, 2, 0], [1, 1, "1/2"]]
    fig, ax = axes3d(title="a scene")
    draw_scene(ax, world, centres=[[0.5, 0.5, 2], [1, 1, -2]])
    assert [t.get_text().strip() for t in ax.texts] == ["A", "B", "C", "D", "O1", "O2"]
    # the triangle outline goes through A, B, C and back to A
    xs, ys, zs = ax.lines[0].get_data_3d()
    assert list(xs) == [0, 2, 0, 0] and list(ys) == [0, 0, 2, 0] and list(zs) == [0, 0, 0, 0]
    assert len(ax.lines) == 1 + 2 * 4              # outline + one ray per centre and world point
    ray = ax.lines[1].get_data_3d()
    assert [float(v[0]) for v in ray] == [0.5, 0.5, 2.0] and [float(v[1]) for v in ray] == [0.0, 0.0, 0.0]
    assert ax.get_title() == "a scene"
    fig.canvas.draw()                              # renders without error


def test_poses_are_drawn_at_their_camera_centres():
    rec = generate("generic", random.Random(3))
    res = solve_scene(scene(rec["world"], rec["bearings"]))
    fig, ax = axes3d()
    draw_poses(ax, rec["world"], res.poses, selected=res.selected)
    labels = [t.get_text().strip() for t in ax.texts][4:]
    assert labels == [f"pose {i}" + (" *" if i == res.selected else "") for i in range(len(res.poses))]
    truth = rec["truth"]
    true_centre = camera_centre(truth["R"], truth["t"])
    k = truth["true_index"]
    ray = ax.lines[1 + 4 * k].get_data_3d()          # the first ray of pose k starts at its centre
    assert [float(v[0]) for v in ray] == pytest.approx(true_centre)


def test_cylinder_passes_through_the_triangle():
    world = [[1, 0, 0], [0, 1, 0], [-1, 0, 0]]     # circumcircle: unit circle about the origin in z = 0
    fig, ax = axes3d()
    draw_cylinder(ax, world, z_range=(-1, 2))
    xs, ys, zs = ax.lines[-1].get_data_3d()
    radii = [(x * x + y * y) ** 0.5 for x, y in zip(xs, ys)]
    assert min(radii) == pytest.approx(1) and max(radii) == pytest.approx(1)
    assert max(abs(z) for z in zs) == pytest.approx(0)


def test_no_matplotlib_says_which_extra(monkeypatch):
    import builtins
    real_import = builtins.__import__

    def fake(name, *args, **kwargs):
        if name.startswith("matplotlib"):
            raise ImportError(name)
        return real_import(name, *args, **kwargs)
    monkeypatch.setattr(builtins, "__import__", fake)
    with pytest.raises(ImportError, match=r"p3p_classify\[plot\]"):
        axes3d()
