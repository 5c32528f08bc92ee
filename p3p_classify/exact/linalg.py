"""Tiny exact 3-vector / 3x3-matrix helpers over any field-like scalars (fmpq or arb).

Vectors are tuples of length 3, matrices tuples of 3 row tuples.  Everything here is
generic so the same code serves exact rationals and certified balls.

>>> from flint import fmpq
>>> m = ((fmpq(2), 0, 0), (0, fmpq(1, 2), 0), (0, 0, fmpq(1)))
>>> inverse(m)[1][1]
2
>>> cross((1, 0, 0), (0, 1, 0))
(0, 0, 1)
"""
from __future__ import annotations

__all__ = ["add", "sub", "scale", "dot", "cross", "norm2", "matvec", "matmul", "transpose",
           "columns", "det", "inverse", "identity"]


def add(u, v):
    """u + v."""
    return tuple(a + b for a, b in zip(u, v))


def sub(u, v):
    """u - v."""
    return tuple(a - b for a, b in zip(u, v))


def scale(s, u):
    """The scalar multiple s u."""
    return tuple(s * a for a in u)


def dot(u, v):
    """The dot product u . v."""
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def cross(u, v):
    """The cross product u x v."""
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def norm2(u):
    """The squared length u . u (exact: no square root)."""
    return dot(u, u)


def matvec(m, u):
    """The matrix-vector product m u."""
    return tuple(dot(row, u) for row in m)


def transpose(m):
    """The transpose of m."""
    return tuple(tuple(m[i][j] for i in range(3)) for j in range(3))


def matmul(m, n):
    """The matrix product m n."""
    nt = transpose(n)
    return tuple(tuple(dot(row, col) for col in nt) for row in m)


def columns(*cols):
    """The matrix whose columns are ``cols``."""
    return transpose(tuple(cols))


def det(m):
    """The determinant of m (the triple product of its rows)."""
    return dot(m[0], cross(m[1], m[2]))


def identity(one=1):
    """The identity matrix with entries of the type of ``one`` (1 -> ints, fmpq(1) -> fmpq, ...)."""
    zero = one - one
    return tuple(tuple(one if i == j else zero for j in range(3)) for i in range(3))


def inverse(m):
    """Inverse by the adjugate (exact over Q); raises ZeroDivisionError if singular."""
    d = det(m)
    if d == 0:
        raise ZeroDivisionError("singular 3x3 matrix")
    c0, c1, c2 = cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1])   # columns of the inverse * d
    return tuple(tuple(c[i] / d for c in (c0, c1, c2)) for i in range(3))
