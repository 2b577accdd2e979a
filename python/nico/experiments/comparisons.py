"""The thesis comparisons (``comparisons.toml``, its fields explained at its top): the thesis's claims, each
with its one rule, and per row ours from a metrics dict beside the thesis's number or claim, the row's kind
and, for a ``compared`` row, whether ours meets the claim by the claim's rule."""

from __future__ import annotations

import dataclasses
import math
import operator
import string
import tomllib
from itertools import pairwise
from pathlib import Path

from nico.experiments.thesis_numbers import thesis

_DATA = tomllib.loads((Path(__file__).parent / "comparisons.toml").read_text())
TABLE: list[dict] = _DATA["row"]
CLAIMS: dict[str, dict] = {claim["id"]: claim for claim in _DATA["claim"]}

#: A row's stored kinds; a compared row is shown as meets or misses.
KINDS = ("compared", "secondary", "input", "by construction", "beyond", "no claim")
#: The kinds judged by their claim's rule: compared rows are counted, secondary ones shown beside them.
JUDGED = ("compared", "secondary")
#: The kinds whose row must say why it is not evidence (or, secondary, why it is not the headline).
NEEDS_WHY = ("secondary", "input", "by construction")


@dataclasses.dataclass
class Row:
    """One reported number: ours beside the thesis's, its kind and, for a compared row, whether ours meets
    the thesis's claim."""

    figure: str  #: thesis figure, table or section
    quantity: str
    ours: float | str
    thesis: float | str | None  #: the thesis's number or claim (None: the thesis gives none)
    kind: str  #: one of KINDS
    ok: bool | None  #: ours meets the claim (compared and secondary rows only; None for the others)
    note: str = ""  #: the deviation's explanation, or how ours was measured
    why: str = ""  #: why an input or by-construction row is not evidence
    reading: str = ""  #: how the claim's rule reads the thesis's words (compared and secondary rows)

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"unknown row kind {self.kind!r}")
        if (self.ok is None) != (self.kind not in JUDGED):
            raise ValueError(
                f"a {self.kind} row with ok={self.ok}: only compared and secondary rows meet or miss"
            )
        if self.kind in NEEDS_WHY and not self.why:
            raise ValueError(f"a {self.kind} row needs its why")

    @classmethod
    def from_dict(cls, row: dict) -> Row:
        """The row back from ``as_dict``'s dict."""
        return cls(**{field.name: row[field.name] for field in dataclasses.fields(cls)})

    @property
    def deviation(self) -> float | None:
        if isinstance(self.ours, (int, float)) and isinstance(self.thesis, (int, float)):
            return float(self.ours) - float(self.thesis)
        return None

    @property
    def verdict(self) -> str:
        """meets or misses for a compared row, "secondary, meets" or "secondary, misses" for a secondary
        one, else its kind."""
        if self.kind in JUDGED:
            met = "meets" if self.ok else "misses"
            return met if self.kind == "compared" else f"secondary, {met}"
        return self.kind

    @property
    def shown_kind(self) -> str:
        """The verdict with the reason beside it: the rule's reading, or why the row is not evidence (a
        secondary row: both)."""
        shown = {"compared": [self.reading], "secondary": [self.reading, self.why]}
        reasons = shown.get(self.kind, [self.why])
        reason = "; ".join(r for r in reasons if r)
        return f"{self.verdict}: {reason}" if reason else self.verdict


def lookup(values: dict, path: str):
    """The value at a dotted path, e.g. ``variants.thesis.mixed.mean``."""
    for part in path.split("."):
        values = values[part]
    return values


class _Formatter(string.Formatter):
    """Format fields are dotted paths; a range in the thesis's text ('0.85-0.95') shows with an en dash."""

    def get_field(self, field_name, args, kwargs):
        return lookup(kwargs, field_name), field_name

    def format_field(self, value, format_spec):
        if isinstance(value, str):
            value = value.replace("-", "–")
        return super().format_field(value, format_spec)


_FORMAT = _Formatter()

_COMPARE = {
    "below": operator.lt,
    "at_most": operator.le,
    "above": operator.gt,
    "at_least": operator.ge,
    "equals": operator.eq,
}


def meets(rule: dict, ours, bound: dict, reference) -> bool:
    """Whether ``ours`` (or the bound value ``rule['of']``) meets one rule. ``bound`` holds the values the
    row binds to the rule's names; ``reference`` is the claim's thesis value, the rule's reference unless it
    names its own (``limit``, or the bound name ``ref``)."""
    value = bound[rule["of"]] if "of" in rule else ours
    if "limit" in rule:
        reference = rule["limit"]
    elif "ref" in rule:
        reference = bound[rule["ref"]]
    elif "scale" in rule:
        reference = rule["scale"] * reference
    test = rule["test"]
    if test in _COMPARE:
        return _COMPARE[test](value, reference)
    if test == "within_abs":
        tol = rule["tol"]
        interval = bound.get(rule.get("interval", ""), math.nan)
        if math.isfinite(interval):
            tol = max(tol, interval)
        return abs(value - reference) <= tol
    if test == "within_rel":
        return abs(value - reference) <= rule["tol"] * reference
    if test == "range":
        return rule["low"] < value < rule["high"]
    if test == "greater_than_metric":
        than = [rule["than"]] if isinstance(rule["than"], str) else rule["than"]
        return all(a > b for a, b in pairwise([value, *(bound[name] for name in than)]))
    raise ValueError(f"unknown rule test {test!r}")


def rules(claim: dict) -> list[dict]:
    """The claim's rule as a list of tables, all of which must hold."""
    rule = claim["rule"]
    return [rule] if isinstance(rule, dict) else rule


def _ours(row: dict, metrics: dict):
    if "text" in row:
        return _FORMAT.format(row["text"], **metrics)
    ours = lookup(metrics, row["metric"])
    if "over" in row:
        ours = ours / lookup(metrics, row["over"])
    return ours


def evaluate(row: dict, metrics: dict, note: str = "") -> Row:
    """The row of the table ``row`` (a dict of comparisons.toml) on ``metrics``; a row citing a claim
    shows the claim's thesis value and, if compared, is judged by the claim's rule."""
    ours = _ours(row, metrics)
    claim = CLAIMS[row["claim_id"]] if "claim_id" in row else None
    source = claim or row
    reference = thesis(source["thesis"]) if "thesis" in source else None
    bound = {name: lookup(metrics, path) for name, path in row.get("bind", {}).items()}
    shown = _FORMAT.format(source["shows"], **bound, ref=reference) if "shows" in source else reference
    kind = row["kind"]
    ok = all(meets(r, ours, bound, reference) for r in rules(claim)) if kind in JUDGED else None
    reading = claim["reading"] if kind in JUDGED else ""
    return Row(row["figure"], row["quantity"], ours, shown, kind, ok, note, row.get("why", ""), reading)


def rows(
    group: str, metrics: dict, notes: dict[str, str] | None = None, skip_absent: bool = False
) -> list[Row]:
    """The group's rows in table order, each with its note from ``notes`` (by row id; a note for no row is a
    KeyError). A row whose metric is absent is left out if it is optional (or with ``skip_absent``);
    otherwise that is a KeyError."""
    notes = notes or {}
    table = [row for row in TABLE if row["group"] == group]
    unknown = set(notes) - {row["id"] for row in table}
    if unknown:
        raise KeyError(f"notes for no row of {group}: {', '.join(sorted(unknown))}")
    out = []
    for row in table:
        if (skip_absent or row.get("optional")) and "metric" in row and not _has(metrics, row["metric"]):
            continue
        try:
            out.append(evaluate(row, metrics, notes.get(row["id"], "")))
        except KeyError as missing:
            raise KeyError(
                f"comparison {row['id']}: {missing} not in its metrics or the thesis's numbers"
            ) from None
    return out


def as_dict(row: Row) -> dict:
    """The row as REPRODUCTION.json and metrics.json carry it: its fields, deviation and verdict."""
    return dataclasses.asdict(row) | {"deviation": row.deviation, "verdict": row.verdict}


def counts(rows: list[dict]) -> dict[str, int]:
    """How many of ``rows`` (evaluated rows as dicts) meet, miss (compared rows), and are of each other
    kind."""
    verdicts, kinds = [r["verdict"] for r in rows], [r["kind"] for r in rows]
    return {"meets": verdicts.count("meets"), "misses": verdicts.count("misses")} | {
        k: kinds.count(k) for k in KINDS[1:]
    }


def _has(metrics: dict, path: str) -> bool:
    try:
        lookup(metrics, path)
    except KeyError:
        return False
    return True
