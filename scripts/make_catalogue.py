"""Regenerate p3p_classify/data/catalogue.jsonl (run from the repository root:
``PYTHONPATH=. python3 scripts/make_catalogue.py``; a few minutes: a Groebner basis per piece of the case
split).  Then paste ``summary_table()`` into README.md and docs/research.md (the test checks both)."""
from pathlib import Path

from p3p_classify.research.catalogue import PATH, build, dumps

if __name__ == "__main__":
    target = Path(__file__).resolve().parent.parent / "p3p_classify" / "data" / PATH
    target.write_text(dumps(build()), encoding="utf-8")
    print(f"wrote {target}")
