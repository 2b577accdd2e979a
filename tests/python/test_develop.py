"""`nico develop --quick` end to end: every stage writes its results, the report shows their numbers, a
run resumes from a later stage."""

import base64
import html
import json
import re
import shutil
import subprocess

import cv2
import numpy as np
import pytest
from cli_output import json_line, nico_command
from nico.cli.rerun import differences
from nico.experiments import report, videos
from nico.experiments.comparisons import TABLE


def nico(*args, cwd):
    return subprocess.run(nico_command(*args), capture_output=True, text=True, cwd=cwd)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("develop")
    out = nico("develop", "--quick", "--out", str(folder / "run"), "--json", cwd=folder)
    assert out.returncode == 0, out.stderr[-2000:]
    return folder / "run", json_line(out.stdout)


def test_every_stage_writes_its_metrics(run):
    folder, metrics = run
    for stage in ("calibrate", "cameras", "babble", "train", "reach", "point", "joint_attention", "peers"):
        saved = json.loads((folder / stage / "metrics.json").read_text())
        assert saved == metrics["stages"][stage]
    assert (folder / "cameras" / "stereo.yaml").is_file()
    assert (folder / "train" / "forward_model.rbfn").is_file()
    assert metrics["samples_total"] == 150
    assert metrics["wall_s"] > 0 and metrics["sim_s"] > 100.0
    assert metrics["stages"]["babble"]["camera_calibration_used"]
    assert metrics["stages"]["calibrate"]["max_angle_error_counts"] < 2.0
    assert metrics["stages"]["reach"]["blind_mean_error_mm"] < 15.0
    peers = metrics["stages"]["peers"]
    assert set(peers["forward_models"]["rbfn_knee"]) == {"50", "100"}  # the N its 150 samples hold
    assert "own babbling" in peers["perception"]


def test_the_robot_is_commanded_over_the_lock_step_bus(run):
    _, metrics = run
    assert metrics["transport"] == "lcm-lockstep"
    stages = metrics["stages"]
    per_stage = sum(s["messages"].get("NICO_JOINT_STATE", 0) for s in stages.values())
    assert metrics["messages"]["NICO_JOINT_STATE"] == per_stage > 0
    assert stages["calibrate"]["messages"]["NICO_MOTOR_COMMAND"] > 0
    assert stages["reach"]["messages"]["NICO_JOINT_COMMAND"] > 0  # the reach node's
    assert stages["train"]["messages"] == {}  # no robot moves while the model is fitted


def test_the_report_shows_the_metrics_files_numbers(run):
    folder, metrics = run
    page = (folder / "report.html").read_text()
    assert "<script" not in page and "http" not in page  # self-contained, offline
    shown = re.findall(r"<td class='ours'>([^<]+)</td>", page)
    reach = metrics["stages"]["reach"]
    assert f"{reach['blind_mean_error_mm']:.3g}" in shown
    assert f"{metrics['stages']['train']['hidden_units']}" in shown
    assert f"id='samples_total'>{metrics['samples_total']}<" in page
    for figure in re.findall(r"data-file='([^']+)'", page):
        assert (folder / figure).is_file()
    assert "data:image/png;base64," in page
    assert (folder / "report.md").read_text().count("|") > 10
    for name, value in metrics["stages"]["peers"]["ratios"].items():
        assert f"<tr><td>{html.escape(name)}</td><td>{value:.3g}</td></tr>" in page


def test_every_report_row_reads_a_metric_of_the_run(run):
    _, metrics = run
    for row in TABLE:
        stage = row["group"].removeprefix("develop.")
        if stage != row["group"]:
            assert row["metric"] in metrics["stages"][stage], row["id"]


def chromium(*args: str) -> str:
    """Headless Chromium in a private network namespace (nothing can leave the machine); returns stdout."""
    command = ["unshare", "-n", "chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run"]
    out = subprocess.run([*command, *args], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    return out.stdout


def test_the_report_renders_in_headless_chromium(run, tmp_path):
    folder, metrics = run
    page = (folder / "report.html").as_uri()
    shot = tmp_path / "report.png"
    chromium(f"--screenshot={shot}", "--window-size=1200,2400", page)
    image = cv2.imread(str(shot))
    assert image is not None and image.shape[:2] == (2400, 1200)
    assert image.std() > 10.0  # tables and figures drawn, not a blank page
    dom = chromium("--dump-dom", page)  # the page as the browser parsed it
    shown = [html.unescape(v) for v in re.findall(r'<td class="ours">([^<]+)</td>', dom)]
    assert f"{metrics['stages']['reach']['blind_mean_error_mm']:.3g}" in shown
    assert f"{metrics['stages']['joint_attention']['mixed_rate']:.3g}" in shown
    assert re.search(rf'id="samples_total">{metrics["samples_total"]}<', dom)
    figures = re.findall(r'<img alt="[^"]*" data-file="([^"]+)" src="data:image/png;base64,([^"]+)"', dom)
    assert len(figures) >= 3
    for name, data in figures:
        assert (folder / name).is_file()
        decoded = cv2.imdecode(np.frombuffer(base64.b64decode(data), np.uint8), cv2.IMREAD_COLOR)
        assert decoded is not None and decoded.shape == cv2.imread(str(folder / name)).shape


#: Loads each clip, waits for its first frame, and writes what the browser decoded into <pre id="out">.
CLIP_PROBE = """<!DOCTYPE html><html><head><base href="{base}"></head><body><pre id="out">{{}}</pre>{videos}
<script>
const out = {{}};
for (const v of document.querySelectorAll("video")) {{
  const src = v.getAttribute("src");
  v.addEventListener("error", () => {{ out[src] = {{error: v.error ? v.error.code : -1}}; show(); }});
  v.addEventListener("loadeddata", () => {{
    const canvas = document.createElement("canvas");
    [canvas.width, canvas.height] = [v.videoWidth, v.videoHeight];
    const g = canvas.getContext("2d");
    g.drawImage(v, 0, 0);
    const rgba = g.getImageData(0, 0, canvas.width, canvas.height).data;
    let sum = 0, squares = 0;
    for (let i = 0; i < rgba.length; i += 4) {{
      const y = (rgba[i] + rgba[i + 1] + rgba[i + 2]) / 3;
      sum += y;
      squares += y * y;
    }}
    const n = rgba.length / 4;
    out[src] = {{duration: v.duration, readyState: v.readyState, width: v.videoWidth, height: v.videoHeight,
                std: Math.sqrt(squares / n - (sum / n) ** 2)}};
    show();
  }});
}}
function show() {{ document.getElementById("out").textContent = JSON.stringify(out); }}
</script></body></html>
"""


def test_the_reports_clips_play_in_headless_chromium(run, tmp_path):
    folder, _ = run
    page = (folder / "report.html").read_text()
    assert page.index(f"data-file='{videos.STILL}'") < page.index("<h2")  # the still of the robot on top
    shown = re.findall(
        r"<video controls preload='metadata' src='([^']+)'></video><figcaption>([^<]+)</figcaption>", page
    )
    clips = {
        f"{stage}/{c.file}": c
        for stage, _ in report.STAGES.items()
        for c in videos.read_manifest(folder / stage)
    }
    assert (
        [src for src, _ in shown]
        == list(clips)
        == [
            "babble/babbling.mp4",
            "reach/blind_reach.mp4",
            "reach/feedback_reach.mp4",
            "point/pointing.mp4",
            "joint_attention/joint_attention.mp4",
        ]
    )
    assert [html.unescape(caption) for _, caption in shown] == [c.caption for c in clips.values()]
    probe = tmp_path / "clips.html"
    elements = "".join(f"<video preload='auto' muted src='{src}'></video>" for src in clips)
    probe.write_text(CLIP_PROBE.format(base=folder.as_uri() + "/", videos=elements))
    # file:// pages are each their own origin unless allowed: the canvas could not be read back otherwise
    dom = chromium(
        "--allow-file-access-from-files", "--virtual-time-budget=20000", "--dump-dom", probe.as_uri()
    )
    decoded = json.loads(html.unescape(re.search(r'<pre id="out">([^<]*)</pre>', dom)[1]))
    for src, clip in clips.items():
        seen = decoded[src]
        assert seen["readyState"] >= 2, (src, seen)  # HAVE_CURRENT_DATA: a frame is decoded
        assert seen["duration"] == pytest.approx(clip.seconds, abs=0.05), src
        assert clip.seconds >= 2.0, src
        assert (seen["width"], seen["height"]) == ((640 if src.startswith("joint") else 320), 240), src
        assert seen["std"] > 10.0, src  # a picture of the scene, not a blank frame


@pytest.mark.slow
def test_the_clips_change_no_metric(run, tmp_path):
    """The run again from babbling on without clips, on the same calibrations: every metric the same but the
    times."""
    folder, metrics = run
    again = tmp_path / "again"
    again.mkdir()
    for name in ("calibrate", "cameras"):
        shutil.copytree(folder / name, again / name)
    out = nico(
        "develop", "--quick", "--no-video", "--out", str(again), "--from", "babble", "--json", cwd=tmp_path
    )
    assert out.returncode == 0, out.stderr[-2000:]
    assert not list(again.glob("*/*.mp4")) and not list(again.glob("*/videos.json"))
    stages = json_line(out.stdout)["stages"]
    timing = re.compile(r"fit_s|time")  # the peers' fit and prediction times, beside rerun's VOLATILE keys
    changed = [d for d in differences(metrics["stages"], stages) if not timing.search(d.rsplit(": ", 1)[0])]
    assert changed == [f"{name}.resumed: 'missing' -> True" for name in ("calibrate", "cameras")]


def test_resume_from_a_later_stage_reuses_the_earlier_results(run, tmp_path):
    folder, metrics = run
    out = nico("develop", "--quick", "--out", str(folder), "--from", "point", "--json", cwd=tmp_path)
    assert out.returncode == 0, out.stderr[-2000:]
    resumed = json_line(out.stdout)
    assert resumed["stages"]["babble"]["resumed"]
    assert resumed["stages"]["point"] == json.loads((folder / "point" / "metrics.json").read_text())
    assert resumed["stages"]["point"]["pointing_max_angle_deg"] == pytest.approx(
        metrics["stages"]["point"]["pointing_max_angle_deg"]
    )


def test_resume_needs_a_finished_earlier_stage(tmp_path):
    out = nico("develop", "--out", str(tmp_path / "empty"), "--from", "train", cwd=tmp_path)
    assert out.returncode != 0
    assert "has no results" in out.stderr
    out = nico("develop", "--from", "nowhere", cwd=tmp_path)
    assert out.returncode == 2 and "unknown stage 'nowhere'; one of calibrate, cameras" in out.stderr
    out = nico("develop", "--stages", "babble,dreaming", cwd=tmp_path)
    assert out.returncode == 2 and "unknown stage 'dreaming'" in out.stderr
    out = nico("develop", "--stages", "train", cwd=tmp_path)
    assert out.returncode == 2 and "need --out" in out.stderr
