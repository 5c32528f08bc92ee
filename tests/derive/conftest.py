"""Helpers for the derive tests: THE TABLE with rows changed (every proof reads decomposition.TABLE when it runs)."""
from __future__ import annotations

import dataclasses

import pytest

from p3p_classify.table import decomposition

ROW = {ts.name: ts for ts in decomposition.TABLE}


def change_table(monkeypatch, drop=(), **rows):
    """Replace rows (name -> dict of field changes) and drop rows by name, for one test."""
    new = tuple(dataclasses.replace(ts, **rows.get(ts.name, {})) for ts in decomposition.TABLE if ts.name not in drop)
    monkeypatch.setattr(decomposition, "TABLE", new)
    return {ts.name: ts for ts in new}


@pytest.fixture
def table(monkeypatch):
    """``table(drop=..., TS3=dict(unless=("TS12",)))`` changes THE TABLE for this test."""
    return lambda drop=(), **rows: change_table(monkeypatch, drop, **rows)
