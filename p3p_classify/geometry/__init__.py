"""Geometry in and out: scenes -> exact parameters, solutions -> camera poses.

Owns: scenes and their parameters (``scenes``), poses (``pose``), choosing a pose with a
fourth point (``fourth_point``) and exact scenes with ground truth (``generator``).

May import: everything below it (``errors``, ``exact``, ``table``, ``engine``).
"""
