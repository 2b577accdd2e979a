"""The report of a `nico develop` run: report.md and report.html, with its figures and the still of the robot
inlined and its clips (experiments.videos) linked by relative paths."""

from __future__ import annotations

import base64
import html
from pathlib import Path

from nico.experiments import comparisons, videos

#: Per stage, what it does; its rows are comparisons.toml's group ``develop.<stage>``.
STAGES = {
    "calibrate": "Encoder calibration against the mechanical limiters (§3.1.3)",
    "cameras": "Peripheral camera calibration from rendered chessboards (§4.2.1)",
    "babble": "Motor babbling, head fixed, 320x240 (§4.2)",
    "train": "Forward model: RBFN by OLS, spread 130, knee margin (§4.2.2)",
    "reach": "Reaching by ITGA from the mid-range posture (§4.2.3, §4.3)",
    "point": "Pointing at out-of-reach targets (§5.2)",
    "joint_attention": (
        "Joint attention: pointing, a simulated caregiver's response, head pose -> object (Ch. 6; the "
        "protocols with the noisy-truth head pose of the image-based estimator's error, then on the robot "
        "itself, every frame rendered)"
    ),
    "peers": (
        "Beyond the thesis: its forward model beside published peers, all learning from this run's babbling "
        "(the other families: nico experiment peers)"
    ),
}
FIGURES = {
    "train": ["knee.png"],
    "reach": ["reach_errors.png"],
    "joint_attention": ["social_delay.png", "head_velocity.png"],
    "peers": ["forward_models.png"],
}


def _fmt(value) -> str:
    if isinstance(value, float):
        return f"{value:.3g}"
    return str(value)


def _thesis(row: comparisons.Row) -> str:
    """The thesis's number or claim with where the thesis states it, or '-'."""
    return "-" if row.thesis is None else f"{_fmt(row.thesis)} ({row.figure})"


def _sections(results: dict, folder: Path) -> list[dict]:
    sections = []
    for stage, what in STAGES.items():
        metrics = results.get(stage)
        if metrics is None:
            continue
        figures = [f"{stage}/{name}" for name in FIGURES.get(stage, []) if (folder / stage / name).is_file()]
        sections.append(
            {
                "stage": stage,
                "what": what,
                "status": metrics.get(
                    "status", "resumed from an earlier run" if metrics.get("resumed") else "done"
                ),
                "wall_s": metrics.get("wall_s"),
                "sim_s": metrics.get("sim_s"),
                # a stage resumed from an earlier run's metrics.json may lack a newer metric
                "rows": [
                    (r.quantity, _fmt(r.ours), _thesis(r), r.shown_kind)
                    for r in comparisons.rows(f"develop.{stage}", metrics, skip_absent=True)
                ],
                "ratios": [(name, _fmt(value)) for name, value in metrics.get("ratios", {}).items()],
                "figures": figures,
                "videos": [
                    (f"{stage}/{clip.file}", clip.caption)
                    for clip in videos.read_manifest(folder / stage)
                    if (folder / stage / clip.file).is_file()
                ],
            }
        )
    return sections


def _times(section: dict) -> str:
    """' Wall 1.2 s, simulated 40 s.' for a stage (what of it is known), or ''."""
    times = []
    if section["wall_s"] is not None:
        times.append(f"wall {section['wall_s']:.1f} s")
    if section["sim_s"] is not None:
        times.append(f"simulated {section['sim_s']:.0f} s")
    return " " + ", ".join(times).capitalize() + "." if times else ""


def write(results: dict, summary: dict, folder: Path) -> dict[str, Path]:
    """report.md and report.html in ``folder``; returns their paths."""
    sections = _sections(results, folder)
    md = [
        "# Nico development report",
        "",
        f"Seed {summary['seed']}{' (quick)' if summary['quick'] else ''}: "
        f"{summary['samples_total']} samples, {summary['sim_s']:.0f} s simulated, "
        f"{summary['wall_s']:.1f} s wall time on this machine.",
        "",
    ]
    if (folder / videos.STILL).is_file():
        md += [f"![Nico in its scene as babbling starts]({videos.STILL})", ""]
    for s in sections:
        md += [f"## {s['stage']}: {s['what']}", "", f"Status: {s['status']}.{_times(s)}", ""]
        if s["rows"]:
            md += ["| metric | ours | thesis | kind |", "|---|---|---|---|"]
            md += [f"| {label} | {ours} | {thesis} | {kind} |" for label, ours, thesis, kind in s["rows"]]
            md.append("")
        if s["ratios"]:
            md += ["| ratio | value |", "|---|---|"]
            md += [f"| {name} | {value} |" for name, value in s["ratios"]]
            md.append("")
        md += [f"![{fig}]({fig})" for fig in s["figures"]]
        md += [f"- [{file}]({file}): {caption}" for file, caption in s["videos"]]
        md.append("")
    paths = {"markdown": folder / "report.md", "html": folder / "report.html"}
    paths["markdown"].write_text("\n".join(md))
    paths["html"].write_text(_html(sections, summary, folder))
    return paths


def _inlined(folder: Path, name: str, alt: str) -> str:
    """An <img> of the PNG ``folder/name``, inlined."""
    data = base64.b64encode((folder / name).read_bytes()).decode("ascii")
    return (
        f"<img alt='{html.escape(alt)}' data-file='{html.escape(name)}' src='data:image/png;base64,{data}'>"
    )


def _html(sections: list[dict], summary: dict, folder: Path) -> str:
    e = html.escape
    body = ["<h1>Nico development report</h1>"]
    if (folder / videos.STILL).is_file():
        still = _inlined(folder, videos.STILL, "Nico in its scene as babbling starts")
        body.append(f"<figure>{still}<figcaption>Nico in its scene as babbling starts.</figcaption></figure>")
    body += [
        f"<p>Seed {summary['seed']}{' (quick)' if summary['quick'] else ''}: "
        f"<span id='samples_total'>{summary['samples_total']}</span> samples, "
        f"<span id='sim_s'>{summary['sim_s']:.0f}</span> s simulated, "
        f"<span id='wall_s'>{summary['wall_s']:.1f}</span> s wall time on this machine.</p>",
    ]
    for s in sections:
        body.append(
            f"<h2 id='{s['stage']}'>{e(s['stage'])}: {e(s['what'])}</h2>"
            f"<p>Status: {e(s['status'])}.{e(_times(s))}</p>"
        )
        if s["rows"]:
            body.append("<table><tr><th>metric</th><th>ours</th><th>thesis</th><th>kind</th></tr>")
            body += [
                f"<tr><td>{e(label)}</td><td class='ours'>{e(ours)}</td><td>{e(thesis)}</td>"
                f"<td class='kind'>{e(kind)}</td></tr>"
                for label, ours, thesis, kind in s["rows"]
            ]
            body.append("</table>")
        if s["ratios"]:
            body.append("<table class='ratios'><tr><th>ratio</th><th>value</th></tr>")
            body += [f"<tr><td>{e(name)}</td><td>{e(value)}</td></tr>" for name, value in s["ratios"]]
            body.append("</table>")
        body += [f"<figure>{_inlined(folder, fig, fig)}</figure>" for fig in s["figures"]]
        body += [
            f"<figure><video controls preload='metadata' src='{e(file)}'></video>"
            f"<figcaption>{e(caption)}</figcaption></figure>"
            for file, caption in s["videos"]
        ]
    style = (
        "body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em}"
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.2em .6em}"
        "img,video{max-width:100%}"
    )
    return (
        "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Nico development report</title>"
        f"<style>{style}</style></head><body>{''.join(body)}</body></html>\n"
    )
