"""The thesis comparisons as data: the claims and their rules, the rows' kinds, and no thesis number written
into the code."""

import ast
import math
import os
import re
from pathlib import Path

import pytest
from nico.core import strict_json
from nico.experiments import comparisons, report, reproduction
from nico.experiments.comparisons import CLAIMS, KINDS, TABLE, evaluate, meets
from nico.experiments.thesis import EXPERIMENTS
from nico.experiments.thesis_numbers import THESIS_NUMBERS, thesis

PACKAGE = Path(comparisons.__file__).parents[1]
LOADER = PACKAGE / "experiments" / "thesis_numbers.py"


def _leaves(values, path=()):
    if isinstance(values, dict):
        for key, value in values.items():
            yield from _leaves(value, (*path, key))
    elif isinstance(values, list):
        for value in values:
            yield from _leaves(value, path)
    else:
        yield path, values


#: The thesis's numbers a scan can tell from ordinary constants: those with a fraction that is not a
#: quarter's multiple. Integers and quarters (2, 5, 10, 100, 130, 400, 640, 0.25, 1.5) are everyday
#: constants — counts, sizes, resolutions, exit codes, a console's width, step fractions — so scanning for
#: them would flag code that has nothing to do with the thesis. The robot section is left out: it describes
#: the robot the simulation is built as (the ball's 19.05 mm in nico.core.vision), an input, not a result.
DISTINCTIVE = {
    value
    for path, value in _leaves(THESIS_NUMBERS)
    if path[0] != "robot" and isinstance(value, float) and value * 4 != round(value * 4)
}

#: Literals equal to a distinctive thesis number that are not that number, by (module, value): why.
ALLOWED = {
    ("skills/reaching/reachability.py", 0.4): "the target box's half-height per unit of depth",
    (
        "skills/forward_models/lwr.py",
        0.4,
    ): "a receptive-field width tried (share of an input's span)",
    ("tools/live_view.py", 0.95): "the height [m] the viewer's camera looks at",
    ("robot/video.py", 0.4): "the font scale of a clip's label",
}


def test_the_distinctive_numbers_are_the_thesis_results():
    assert {0.95, 0.62, 0.85, 2.08, 0.67, 0.26, 0.4} == DISTINCTIVE


def test_no_module_but_the_loader_writes_a_thesis_number():
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if path == LOADER:
            continue
        name = path.relative_to(PACKAGE).as_posix()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if (
                isinstance(node, ast.Constant)
                and type(node.value) in (int, float)
                and node.value in DISTINCTIVE
                and (name, node.value) not in ALLOWED
            ):
                found.append(f"{name}:{node.lineno}: {node.value}")
    assert not found, "thesis numbers as literals (read them with thesis(key)): " + ", ".join(found)


def test_every_allowance_is_still_needed():
    for name, value in ALLOWED:
        tree = ast.parse((PACKAGE / name).read_text())
        assert any(isinstance(n, ast.Constant) and n.value == value for n in ast.walk(tree)), name


ROW_FIELDS = {"id", "group", "figure", "quantity", "kind", "why", "metric", "over", "text", "optional"}
ROW_FIELDS |= {"claim_id", "bind", "thesis", "shows"}
CLAIM_FIELDS = {"id", "where", "words", "thesis", "shows", "reading", "rule"}
RULE_TESTS = {"below", "at_most", "above", "at_least", "equals", "within_abs", "within_rel", "range"}
RULE_TESTS |= {"greater_than_metric"}


def test_rows_have_unique_ids_known_groups_and_fields():
    groups = set(EXPERIMENTS) | {f"develop.{stage}" for stage in report.STAGES}
    ids = [row["id"] for row in TABLE]
    assert len(ids) == len(set(ids))
    for row in TABLE:
        assert row["group"] in groups, row["id"]
        assert set(row) <= ROW_FIELDS and {"id", "group", "figure", "quantity", "kind"} <= set(row), row["id"]
        assert ("metric" in row) != ("text" in row), row["id"]
        assert row["id"].startswith(row["group"] + "."), row["id"]
    # every experiment and stage has its rows, but develop's peers stage, whose numbers are its ratio table
    assert {row["group"] for row in TABLE} == groups - {"develop.peers"}


def test_every_row_has_a_kind_and_the_non_evidence_says_why():
    for row in TABLE:
        assert row["kind"] in KINDS, row["id"]
        if row["kind"] in comparisons.NEEDS_WHY:
            assert row.get("why", "").strip(), f"{row['id']}: a {row['kind']} row says why"
        if row["kind"] == "compared":
            assert "why" not in row, row["id"]


def test_a_compared_row_cites_a_claim_and_takes_its_thesis_value_from_it():
    for row in TABLE:
        if row["kind"] in comparisons.JUDGED:
            assert row.get("claim_id") in CLAIMS, row["id"]
        if "claim_id" in row:
            assert row["claim_id"] in CLAIMS, row["id"]
            assert not {"thesis", "shows"} & set(row), f"{row['id']}: the claim gives the thesis column"


def test_claims_have_unique_ids_fields_and_rows():
    ids = [claim["id"] for claim in comparisons._DATA["claim"]]
    assert len(ids) == len(set(ids))
    cited = {row.get("claim_id") for row in TABLE}
    for claim in CLAIMS.values():
        assert set(claim) <= CLAIM_FIELDS, claim["id"]
        assert {"id", "where", "words", "reading", "rule"} <= set(claim), claim["id"]
        assert claim["id"] in cited, f"claim {claim['id']} is reported by no row"


#: The thesis's text: NICO_THESIS_TEXT, else the project's shared reference beside the checkout.
THESIS_TEXT = Path(__file__).resolve().parents[3] / "shared" / "reference" / "thesis.txt"


def _thesis_text() -> str:
    path = Path(os.environ.get("NICO_THESIS_TEXT", THESIS_TEXT))
    if not path.is_file():
        pytest.skip(f"the thesis's text is not at {path} (set NICO_THESIS_TEXT)")
    return " ".join(path.read_text().split())


def test_every_claim_quotes_the_thesis_verbatim():
    text = _thesis_text()
    for claim in CLAIMS.values():
        for fragment in claim["words"].split(" … "):
            assert " ".join(fragment.split()) in text, f"{claim['id']}: {fragment!r} not in the thesis"


def test_every_thesis_key_exists():
    for entry in [*TABLE, *CLAIMS.values()]:
        if "thesis" in entry:
            thesis(entry["thesis"])


def _names(rule: dict) -> set[str]:
    """The bound names a rule reads (its interval is optional: a row may bind none)."""
    than = rule.get("than", [])
    return {*([than] if isinstance(than, str) else than), *(rule[k] for k in ("ref", "of") if k in rule)}


def test_every_rule_is_a_known_test_with_a_reference_and_its_names_bound():
    for claim in CLAIMS.values():
        for rule in comparisons.rules(claim):
            assert rule["test"] in RULE_TESTS, claim["id"]
            needs_reference = rule["test"] not in ("range", "greater_than_metric")
            own = {"limit", "ref"} & set(rule)
            assert not needs_reference or own or "thesis" in claim, claim["id"]
    for row in TABLE:
        if row["kind"] in comparisons.JUDGED:
            names = set().union(*map(_names, comparisons.rules(CLAIMS[row["claim_id"]])))
            assert names <= set(row.get("bind", {})), row["id"]


def _paths(row: dict) -> list[str]:
    """Every metric path the row reads."""
    paths = [row[k] for k in ("metric", "over") if k in row] + list(row.get("bind", {}).values())
    if "text" in row:
        paths += re.findall(r"{([^}:]+)", row["text"])
    return paths


def _metrics(paths: list[str], value: float) -> dict:
    """A metrics dict holding ``value`` at every one of ``paths``."""
    metrics: dict = {}
    for path in paths:
        *parents, leaf = path.split(".")
        node = metrics
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = value
    return metrics


VALUES = (0.01, 0.5, 0.9, 1.0, 2.0, 3.0, 100.0)  #: none zero: a ratio row divides by one


def test_only_compared_and_secondary_rows_ever_meet_or_miss():
    for row in TABLE:
        for value in VALUES:
            evaluated = evaluate(row, _metrics(_paths(row), value))
            assert evaluated.kind == row["kind"], row["id"]
            if row["kind"] == "compared":
                assert isinstance(evaluated.ok, bool), row["id"]
                assert evaluated.verdict == ("meets" if evaluated.ok else "misses"), row["id"]
            elif row["kind"] == "secondary":
                assert evaluated.verdict == f"secondary, {'meets' if evaluated.ok else 'misses'}", row["id"]
            else:
                assert evaluated.ok is None and evaluated.verdict == row["kind"], row["id"]


def test_rows_citing_one_claim_are_judged_by_the_claims_rule():
    """A secondary row too: the fast path's row and the robot's are judged by one rule, their claim's."""
    for row in TABLE:
        if row["kind"] not in comparisons.JUDGED:
            continue
        claim = CLAIMS[row["claim_id"]]
        reference = thesis(claim["thesis"]) if "thesis" in claim else None
        for value in VALUES:
            metrics = _metrics(_paths(row), value)
            bound = {name: value for name in row.get("bind", {})}
            ours = 1.0 if "over" in row else value  # a ratio of two paths holding value
            expected = all(meets(rule, ours, bound, reference) for rule in comparisons.rules(claim))
            assert evaluate(row, metrics).ok is expected, row["id"]


def test_no_group_counts_one_measurement_of_a_claim_twice():
    seen = set()
    for row in TABLE:
        if row["kind"] == "compared":
            key = (row["group"], row["claim_id"], row.get("metric"), row.get("over"))
            assert key not in seen, f"{row['id']} repeats a compared row of its group"
            seen.add(key)


@pytest.mark.parametrize(
    ("rule", "ours", "expected"),
    [
        ({"test": "below", "limit": 5.0}, 4.9, True),
        ({"test": "below", "limit": 5.0}, 5.0, False),
        ({"test": "at_most", "limit": 2}, 2, True),
        ({"test": "at_most", "limit": 2}, 3, False),
        ({"test": "above", "limit": 1.5}, 1.5, False),
        ({"test": "above"}, 2.0, False),  # not above the thesis's 2.0
        ({"test": "at_least", "limit": 0.9}, 0.9, True),
        ({"test": "equals", "limit": 1.0}, 1.0, True),
        ({"test": "equals", "limit": 1.0}, 0.95, False),
        ({"test": "within_abs", "tol": 0.2}, 2.15, True),  # the thesis's reference: 2.0
        ({"test": "within_abs", "tol": 0.2}, 2.3, False),
        ({"test": "within_rel", "tol": 0.25}, 2.5, True),
        ({"test": "within_rel", "tol": 0.25}, 1.4, False),
        ({"test": "range", "low": 0.0, "high": 0.1}, 0.05, True),
        ({"test": "range", "low": 0.0, "high": 0.1}, 0.0, False),
        ({"test": "at_most", "scale": 1.5}, 3.0, True),  # 1.5 × the thesis's 2.0
        ({"test": "at_most", "scale": 1.5}, 3.1, False),
        ({"test": "within_abs", "ref": "other", "tol": 1.0}, 4.0, True),  # other: 3.0
        ({"test": "below", "limit": 0.05, "of": "p"}, 99.0, True),  # p: 0.01, ours not looked at
        ({"test": "greater_than_metric", "than": "other"}, 3.5, True),
        ({"test": "greater_than_metric", "than": ["other", "p"]}, 3.5, True),
        ({"test": "greater_than_metric", "than": ["p", "other"]}, 3.5, False),  # not falling
    ],
)
def test_each_rule_test(rule, ours, expected):
    assert meets(rule, ours, {"other": 3.0, "p": 0.01}, 2.0) is expected


def test_an_interval_widens_the_tolerance_when_bound_larger_and_finite():
    rule = {"test": "within_abs", "tol": 0.05, "interval": "ci"}
    assert meets(rule, 0.95, {"ci": 0.1}, 0.85)
    assert not meets(rule, 0.95, {"ci": 0.01}, 0.85)
    assert not meets(rule, 0.95, {"ci": math.nan}, 0.85)
    assert not meets(rule, 0.95, {}, 0.85)  # a row binding no interval: tol alone
    assert meets(rule, 0.89, {}, 0.85)


def _row(**fields) -> dict:
    """A row of group x reading metric a.b, of kind no claim unless ``fields`` say otherwise."""
    row = {"id": "x.y", "group": "x", "figure": "F", "quantity": "q", "metric": "a.b", "kind": "no claim"}
    return row | fields


def test_a_row_shows_the_thesis_number_or_its_claim():
    metrics = {"a": {"b": 4.0}, "c": 2.0, "rate": 0.96}
    assert evaluate(_row(), metrics) == comparisons.Row("F", "q", 4.0, None, "no claim", None)
    ratio = evaluate(_row(over="c", thesis="fig4_10_small_steps.mean_error_mm"), metrics)
    assert (ratio.ours, ratio.thesis) == (2.0, thesis("fig4_10_small_steps.mean_error_mm"))
    shown = evaluate(_row(thesis="fig4_8_itga_320.blind_errors_mostly_below_mm", shows="< {ref:g}"), metrics)
    assert shown.thesis == "< 5"
    assert evaluate(_row(shows="≈ {c:g} here", bind={"c": "c"}), metrics).thesis == "≈ 2 here"
    table = _row(thesis="table6_1.this_thesis", shows="{ref.objects}, {ref.rate}")
    assert evaluate(table, metrics).thesis == "6, 0.85–0.95"  # the thesis's range with an en dash
    text = {k: v for k, v in _row().items() if k != "metric"} | {"text": "{rate:.1f}"}
    assert evaluate(text, metrics).ours == "1.0"


def test_a_compared_row_is_judged_and_shown_by_its_claim():
    knee = _row(kind="compared", claim_id="fig4_6.knee_at_optimal_margin", bind={"optimal": "c"})
    near = evaluate(knee, {"a": {"b": 2.5}, "c": 2.0})
    assert (near.ok, near.verdict, near.thesis) == (True, "meets", "≈ the optimal margin (2 mm here)")
    assert near.shown_kind == "meets: " + CLAIMS["fig4_6.knee_at_optimal_margin"]["reading"]
    far = evaluate(knee, {"a": {"b": 4.0}, "c": 2.0})
    assert (far.ok, far.verdict) == (False, "misses")
    both = _row(kind="compared", claim_id="fig5_6.larger_step_more_curved")
    both["bind"] = {"baseline": "c", "sign_test_p": "p"}
    assert evaluate(both, {"a": {"b": 4.0}, "c": 2.0, "p": 0.01}).ok is True
    assert evaluate(both, {"a": {"b": 4.0}, "c": 2.0, "p": 0.2}).ok is False  # every rule must hold


def test_a_row_holds_its_kind_consistently():
    with pytest.raises(ValueError, match="only compared and secondary rows"):
        comparisons.Row("F", "q", 1.0, 2.0, "input", True, why="tuned")
    with pytest.raises(ValueError, match="only compared and secondary rows"):
        comparisons.Row("F", "q", 1.0, 2.0, "compared", None)
    with pytest.raises(ValueError, match="only compared and secondary rows"):
        comparisons.Row("F", "q", 1.0, 2.0, "secondary", None, why="a stand-in")
    with pytest.raises(ValueError, match="needs its why"):
        comparisons.Row("F", "q", 1.0, 2.0, "secondary", True)
    with pytest.raises(ValueError, match="needs its why"):
        comparisons.Row("F", "q", 1.0, 2.0, "by construction", None)
    with pytest.raises(ValueError, match="unknown row kind"):
        comparisons.Row("F", "q", 1.0, 2.0, "meets", None)
    tuned = comparisons.Row("F", "q", 1.0, 2.0, "input", None, why="tuned to it")
    assert (tuned.verdict, tuned.shown_kind) == ("input", "input: tuned to it")
    assert comparisons.Row.from_dict(comparisons.as_dict(tuned)) == tuned


def test_the_summary_counts_only_compared_rows(tmp_path):
    made = [
        comparisons.Row("F", "met", 1.0, 1.0, "compared", True),
        comparisons.Row("F", "missed", 1.0, 2.0, "compared", False),
        comparisons.Row("F", "fast met", 1.0, 1.0, "secondary", True, why="the stand-in", reading="equal"),
        comparisons.Row("F", "fast missed", 1.0, 2.0, "secondary", False, why="the stand-in"),
        comparisons.Row("F", "tuned", 2.0, 2.0, "input", None, why="tuned"),
        comparisons.Row("F", "trivial", 1.0, "grows", "by construction", None, why="geometry"),
        comparisons.Row("F", "ours", 1.0, None, "beyond", None),
        comparisons.Row("F", "shown", 1.0, None, "no claim", None),
    ]
    rows = [comparisons.as_dict(r) for r in made]
    results = {"encoders": {"title": "t", "wall_s": 1.0, "metrics": {}, "rows": rows, "figures": []}}
    summary = {"command": "c", "date": "d", "wall_s": 1.0, "machine": "m", "executor": "e", "mode": "M"}
    summary["out"] = str(tmp_path)
    paths = reproduction.write(results, summary, tmp_path, tmp_path / "REPRODUCTION.md")
    markdown = paths["markdown"].read_text()
    assert "**1 meet, 1 miss** of the thesis's claims; 2 secondary" in markdown
    assert "1 inputs, 1 by construction, 1 beyond" in markdown
    assert "| input: tuned |" in markdown and "| by construction: geometry |" in markdown
    assert "| secondary, meets: equal; the stand-in |" in markdown
    assert "| secondary, misses: the stand-in |" in markdown
    assert "| misses |" in markdown and "| meets |" in markdown
    written = strict_json.loads(paths["json"].read_text())
    assert (written["summary"]["met"], written["summary"]["compared"]) == (1, 2)
    assert [r["kind"] for r in written["experiments"]["encoders"]["rows"]] == [r.kind for r in made]


def test_a_missing_metric_names_its_row_and_optional_rows_are_left_out():
    with pytest.raises(KeyError, match="encoders.zero_spread"):
        comparisons.rows("encoders", {"max_angle_error_counts": 0.5})
    with pytest.raises(KeyError, match="encoders.no_such_row"):
        comparisons.rows("encoders", {}, {"encoders.no_such_row": "a typo"})
    metrics = {"optimal_spread_avg": 130.0, "random_over_ols_max": 1.5}
    metrics["margin"] = {"160": {"400": {"knee_margin_mm_mean": 3.0, "optimal_margin_mm": 3.0}}}
    metrics["wrists_frozen"] = {"samples_4dof_matching_6dof_at_400": 120.0}
    metrics["stereo_rms_160_minus_320_mm"] = 1.9
    metrics["margin_vs_stereo_error"] = {"optimal_margin_per_rms_mm": 0.9}
    figures = [r.figure for r in comparisons.rows("rbfn", metrics)]
    assert figures == ["Fig. 4.3", "Fig. 4.5/4.6", "Fig. 4.7", "Fig. 4.4", "Fig. 4.4", "§5.1.1"]
    assert [
        r.quantity for r in comparisons.rows("develop.cameras", {"k1_rel_error": 0.01}, skip_absent=True)
    ] == ["K1 relative error"]


def test_the_develop_report_shows_each_rows_kind(tmp_path):
    results = {"train": {"hidden_units": 160, "margin_mm": 3.0, "training_rmse_mm": 1.0, "wall_s": 1.0}}
    results["babble"] = {"samples": 400, "visible_fraction": 0.5, "perception_mean_error_mm": 1.0}
    summary = {"seed": 0, "quick": False, "samples_total": 400, "sim_s": 1.0, "wall_s": 1.0}
    paths = report.write(results, summary, tmp_path)
    markdown = paths["markdown"].read_text()
    claim = CLAIMS["sec4_3.hidden_units"]
    assert f"| hidden units | 160 | 100 (§4.3) | misses: {claim['reading']} |" in markdown
    assert "| knee margin [mm] | 3 | - | no claim |" in markdown
    assert "| samples kept | 400 | 400 (§4.3) | input: " in markdown
    assert "<td class='kind'>misses: " in paths["html"].read_text()


def test_the_joint_attention_claims_are_counted_once_each_from_the_robot():
    """§6.3.2's rates and Fig. 6.7's delay: among the experiments, the one counted row of each claim is the
    robot's (attend); the fast path's rows of the same claims are secondary, judged by the same rule."""
    claims = ("sec6_3_2.same_subject", "sec6_3_2.cross_subject", "sec6_3_2.mixed", "fig6_7.delay_mean")
    for claim in (*claims, "fig6_7.delay_sd"):
        rows = [r for r in TABLE if r.get("claim_id") == claim and not r["group"].startswith("develop.")]
        counted = [r["group"] for r in rows if r["kind"] == "compared"]
        assert counted == ["attend"], claim
        assert {r["group"] for r in rows if r["kind"] == "secondary"} == {"attention"}, claim
