"""An evaluation for people: the terminal table, Markdown, and plots (``--plots DIR``, matplotlib).

Columns: found at each tolerance (percent of the scored scenes), ``input`` (percent of the scenes
missed at the middle tolerance because the float64 input itself has no exact solution that close:
the rounding control), recovered (percent of exact poses matched), spurious poses per scene split as
nan / invalid / unmatched, duplicates per scene, the median rotation error of the pose nearest the
truth, and the median time of one call.  Curve scenes are listed apart: they are not scored.
Calls that raised (or returned something that is not a list of poses) are counted as returning
nothing and named below the table, so a broken solver does not pass for a weak one.
"""
from __future__ import annotations

__all__ = ["text_table", "markdown", "plots", "table_rows"]


def _pct(v) -> str:
    return "-" if v is None else f"{100 * v:.1f}"


def _num(v, fmt="{:.2f}") -> str:
    return "-" if v is None else fmt.format(v)


def table_rows(report, by_stratum: bool = False) -> tuple[list, list]:
    """(header, rows of strings) shared by the terminal table and Markdown; ``by_stratum``: the strata rows."""
    mid = report.match_tol
    lead = ["solver", "kind"] + (["stratum"] if by_stratum else [])
    header = lead + ["n"] + [f"found {t}" for t in report.tolerances] + [
        f"input@{mid}", "recovered", "nan", "invalid", "unmatched", "dup", "rot err med", "time us"]
    rows = []
    for r in (report.strata_rows if by_stratum else report.rows):
        explained = None if r["explained"] is None else r["explained"].get(mid)
        rot = r["rotation_error"]["median"] if r["rotation_error"] else None
        rows.append([r[k] for k in lead] + [str(r["n"])] + [_pct(r["found"][t]) for t in report.tolerances] + [
            _pct(explained), _pct(r["recovered"]), _num(r["nan"]), _num(r["invalid"]), _num(r["unmatched"]),
            _num(r["duplicates"]), _num(rot, "{:.1e}"), _num(r["time_us"]["median"] if r["time_us"] else None, "{:.1f}")])
    return header, rows


def _curve_lines(report) -> list[str]:
    out = []
    for r in report.rows:
        if r["curve_n"]:
            out.append(f"{r['solver']} on {r['kind']}: {r['curve_n']} curve scene(s), not scored; "
                       f"a valid pose in {_pct(r['curve_valid'])}% of them")
    return out


def _error_lines(report) -> list[str]:
    out = []
    for r in report.rows:
        if r.get("errors"):
            out.append(f"{r['solver']} on {r['kind']}: {r['errors']} of {r['n'] + r['curve_n']} calls raised an "
                       "exception or returned something that is not a list of (R, t); counted as returning no pose")
    return out


def text_table(report, by_stratum: bool = False) -> str:
    """Aligned columns for a terminal, then the curve scenes and a legend."""
    header, rows = table_rows(report, by_stratum)
    widths = [max(len(x) for x in col) for col in zip(header, *rows)]
    text = header.index("n")
    fmt = lambda cells: "  ".join(c.rjust(w) if i >= text else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths)))  # noqa: E731
    lines = [fmt(header), fmt(["-" * w for w in widths])] + [fmt(r) for r in rows]
    lines += _error_lines(report) + _curve_lines(report)
    lines.append(f"found/input/recovered in percent of the n scored scenes; nan/invalid/unmatched/dup per scene "
                 f"(matched at {report.match_tol}); input = misses at {report.match_tol} explained by the float64 input")
    return "\n".join(lines)


def markdown(report, by_stratum: bool = False) -> str:
    """The same table in Markdown, with the curve scenes below it."""
    header, rows = table_rows(report, by_stratum)
    text = header.index("n")
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" if i < text else "---:" for i in range(len(header))) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    notes = _error_lines(report) + _curve_lines(report)
    if notes:
        lines += [""] + [f"- {c}" for c in notes]
    return "\n".join(lines) + "\n"


def plots(report, scores_dir: str) -> list[str]:
    """Found-rate bars per kind at each tolerance, and per solver the error distribution per kind; PNG paths."""
    import os

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(scores_dir, exist_ok=True)
    solvers = list(dict.fromkeys(r["solver"] for r in report.rows))
    kinds = list(dict.fromkeys(r["kind"] for r in report.rows))
    by = {(r["solver"], r["kind"]): r for r in report.rows}
    paths = []
    for tol in report.tolerances:
        fig, ax = plt.subplots(figsize=(max(6, len(kinds) * 0.9), 4))
        width = 0.8 / max(len(solvers), 1)
        for s_i, solver in enumerate(solvers):
            vals = [100 * (by[(solver, k)]["found"][tol] or 0) if (solver, k) in by else 0 for k in kinds]
            ax.bar([i + s_i * width for i in range(len(kinds))], vals, width, label=solver)
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(kinds))], kinds, rotation=45, ha="right")
        ax.set_ylabel(f"true pose found within {tol} (%)")
        ax.set_ylim(0, 120)                      # room above the bars for the legend
        ax.set_yticks(range(0, 101, 20))
        ax.legend(ncol=len(solvers), loc="upper center", fontsize=8)
        fig.tight_layout()
        path = os.path.join(scores_dir, f"found_{tol}.png")
        fig.savefig(path, dpi=100)
        plt.close(fig)
        paths.append(path)
    floor = 1e-17                       # exact hits (distance 0) drawn at the floor of the log scale
    for solver in solvers:
        fig, ax = plt.subplots(figsize=(max(6, len(kinds) * 0.9), 4))
        data, labels = [], []
        for k in kinds:
            vals = [max(d, floor) for d in report.distances.get((solver, k), []) if d is not None]
            if vals:
                data.append(vals)
                labels.append(k)
        if data:
            ax.boxplot(data, whis=(0, 100))
            ax.set_xticks(range(1, len(labels) + 1), labels, rotation=45, ha="right")
        ax.set_yscale("log")
        ax.set_ylabel("distance from the truth to the nearest pose")
        ax.set_title(f"{solver}: error per kind (whiskers: min, max)", fontsize=10)
        fig.tight_layout()
        path = os.path.join(scores_dir, f"errors_{solver.replace(':', '_').replace('/', '_')}.png")
        fig.savefig(path, dpi=100)
        plt.close(fig)
        paths.append(path)
    return paths
