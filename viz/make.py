"""Every committed figure under viz/, from one script, and the record of what each was made from.

    .venv/bin/python viz/make.py [--only NAME ...] [--workers N] [--check]

- ``layout.png``, ``cone_bypass.png``: the replay, screenshotted in the native Rerun viewer run
  headless (Mesa's software Vulkan, ``apt-get install mesa-vulkan-drivers``; the viewer binds
  127.0.0.1 and is stopped afterwards);
- ``sweeps/<name>.png``: ``flexsim sweep <name> --plot viz/sweeps/<name>.png`` (results kept in
  ``out/viz-sweeps/<name>`` so a second run only redraws);
- ``console.png``: ``flexsim drive`` in a real terminal (tmux, 80x40), the screen captured with
  its colours and drawn cell by cell (PIL, DejaVu Sans Mono).

``viz/figures.json`` records, per figure, the files it is drawn from and a SHA-256 over their
contents; ``tests/test_viz.py`` recomputes it, so a change to the drawing code or the data fails
the tests until the figures are regenerated (pixels are never compared: the viewer and the fonts
differ between machines). ``--check`` does the same comparison without drawing anything.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VIZ = ROOT / "viz"
MANIFEST = VIZ / "figures.json"
SCENARIOS = "flexsim/data/scenarios"
RECORD_CODE = ["flexsim/record/write.py", "viz/make.py"]

# figure -> the files (or folders) it is drawn from, relative to the repository
FIGURES: dict[str, list[str]] = {
    "layout.png": [*RECORD_CODE, f"{SCENARIOS}/broken_light"],
    "cone_bypass.png": [*RECORD_CODE, f"{SCENARIOS}/cone"],
    **{
        f"sweeps/{n}.png": [
            "flexsim/sweep/plot.py",
            f"flexsim/data/sweeps/{n}.yaml",
            f"{SCENARIOS}/{n}",
        ]
        for n in ("broken_light", "cone", "left_lane", "pedestrian")
    },
    "console.png": ["flexsim/cli/drive.py", "viz/make.py", f"{SCENARIOS}/cone"],
}


def digest(inputs: list[str]) -> str:
    """SHA-256 over the named files' paths and contents (folders: every file below, sorted)."""
    h = hashlib.sha256()
    for rel in inputs:
        p = ROOT / rel
        files = (
            sorted(f for f in p.rglob("*") if f.is_file() and "__pycache__" not in f.parts)
            if p.is_dir()
            else [p]
        )
        for f in files:
            h.update(str(f.relative_to(ROOT)).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


def stale() -> list[str]:
    """Figures whose recorded inputs hash differs from their inputs now (or that are missing)."""
    recorded = json.loads(MANIFEST.read_text()) if MANIFEST.exists() else {}
    return [
        name
        for name, inputs in FIGURES.items()
        if recorded.get(name, {}).get("sha256") != digest(inputs) or not (VIZ / name).exists()
    ]


# --- the replay ----------------------------------------------------------------------------------


def screenshot(
    rrd: Path, at_s: float, out: Path, size: str = "1600x1000", port: int = 9911
) -> None:
    from rerun.experimental import ViewerClient

    from flexsim.record import viewer as rviewer
    from flexsim.record import write as record

    proc = subprocess.Popen(
        [
            rviewer.rerun_executable(),
            "--headless",
            "--bind",
            "127.0.0.1",
            "--port",
            str(port),
            "--window-size",
            size,
            str(rrd),
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,  # `rerun` is a wrapper around the viewer binary: stop both
    )
    try:
        client = None
        for _ in range(60):
            try:
                client = ViewerClient.connect(f"rerun+http://127.0.0.1:{port}/proxy")
                break
            except Exception:  # noqa: BLE001 - whatever the client raises while the viewer starts
                time.sleep(0.5)
        if client is None:
            raise SystemExit(
                "the headless viewer did not come up (apt-get install mesa-vulkan-drivers)"
            )
        time.sleep(3.0)  # let it load the file
        client.set_time(record.TIMELINE, duration=at_s, play_state="paused")
        time.sleep(1.5)
        client.save_screenshot(str(out))
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(timeout=10)


def replay(name: str, scenario_name: str, case: str, at_s: float, duration_s: float | None) -> None:
    from flexsim.harness import loop, scenario
    from flexsim.record import write as record

    s = scenario.get(scenario_name)
    result = loop.run(s, s.case(case), duration_s=duration_s)
    with tempfile.TemporaryDirectory() as tmp:
        rrd = record.save_rrd(result.trace, Path(tmp) / f"{name}.rrd", net_file=result.net_file)
        screenshot(rrd, at_s, VIZ / name)


# --- sweeps --------------------------------------------------------------------------------------


def sweep(name: str, workers: int) -> None:
    out = ROOT / "out" / "viz-sweeps" / name.split("/")[1].removesuffix(".png")
    n = out.name
    before = (VIZ / name).stat().st_mtime if (VIZ / name).exists() else 0.0
    # exit 1 is a sweep that derives no rule (cone: none is safe over all densities): still a figure
    code = subprocess.run(
        [
            sys.executable,
            "-m",
            "flexsim",
            "sweep",
            n,
            "--workers",
            str(workers),
            "--out",
            str(out),
            "--plot",
            str(VIZ / name),
            "--quiet",
            *(["--resume"] if out.exists() else []),
        ],
        cwd=ROOT,
        check=False,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    ).returncode
    if code not in (0, 1) or (VIZ / name).stat().st_mtime <= before:
        raise SystemExit(f"flexsim sweep {n} failed (exit {code})")


# --- the console ---------------------------------------------------------------------------------


def terminal_png(ansi: str, out: Path, cols: int = 80) -> None:
    """A captured terminal screen (ANSI colours) drawn cell by cell in a monospace font (PIL)."""
    import matplotlib
    from PIL import Image, ImageDraw, ImageFont
    from rich.color import ColorType
    from rich.console import Console
    from rich.terminal_theme import MONOKAI
    from rich.text import Text

    fonts = Path(matplotlib.get_data_path()) / "fonts" / "ttf"
    regular = ImageFont.truetype(str(fonts / "DejaVuSansMono.ttf"), 15)
    bold = ImageFont.truetype(str(fonts / "DejaVuSansMono-Bold.ttf"), 15)
    cw, ch = regular.getbbox("M")[2], 19
    lines = ansi.rstrip("\n").split("\n")
    bg = MONOKAI.background_color
    img = Image.new("RGB", (cols * cw + 24, len(lines) * ch + 24), tuple(bg))
    draw = ImageDraw.Draw(img)
    con = Console(
        width=cols, color_system="truecolor", force_terminal=True, file=open(os.devnull, "w")
    )  # noqa: SIM115

    def rgb(color, default):
        if color is None or color.type is ColorType.DEFAULT:
            return tuple(default)
        return tuple(color.get_truecolor(MONOKAI))

    for row, line in enumerate(lines):
        col = 0
        for seg in con.render(
            Text.from_ansi(line), con.options.update(no_wrap=True, overflow="ignore")
        ):
            if seg.control or seg.text == "\n":
                continue
            st = seg.style
            fg = rgb(st.color if st else None, MONOKAI.foreground_color)
            if st and st.dim:
                fg = tuple(int(c * 0.6 + b * 0.4) for c, b in zip(fg, bg, strict=True))
            font = bold if st and st.bold else regular
            for char in seg.text:
                x, y = 12 + col * cw, 12 + row * ch
                if st and st.bgcolor is not None and st.bgcolor.type is not ColorType.DEFAULT:
                    draw.rectangle((x, y, x + cw, y + ch), fill=rgb(st.bgcolor, bg))
                draw.text((x, y), char, font=font, fill=fg)
                col += 1
    img.save(out)


def console(name: str) -> None:
    """``flexsim drive cone`` at 4x in tmux; the screen while the override holds, as PNG."""
    from rich.text import Text

    if not shutil.which("tmux"):
        raise SystemExit("the console screenshot needs tmux (apt-get install tmux)")
    session = f"flexsim-viz-{os.getpid()}"
    cmd = (
        f"cd {ROOT} && PYTHONPATH={ROOT} {sys.executable} -m flexsim drive cone --speed 4; sleep 60"
    )
    subprocess.run(
        ["tmux", "new-session", "-d", "-s", session, "-x", "80", "-y", "40", cmd], check=True
    )
    try:

        def screen() -> str:
            return subprocess.run(
                ["tmux", "capture-pane", "-p", "-e", "-t", session],
                capture_output=True,
                text=True,
                check=True,
            ).stdout

        def wait_for(text: str, timeout: float) -> None:
            end = time.monotonic() + timeout
            while text not in Text.from_ansi(screen()).plain:
                if time.monotonic() > end:
                    raise SystemExit(f"drive never showed {text!r}")
                time.sleep(0.2)

        wait_for("say>", 120)
        wait_for("time       3", 60)  # t = 30 s: near the cone, so the rule holds within the window
        subprocess.run(
            ["tmux", "send-keys", "-t", session, "you may use the opposite lane", "Enter"],
            check=True,
        )
        wait_for("override use_opposite_lane", 60)
        time.sleep(1.5)
        terminal_png(screen(), VIZ / name)
    finally:
        subprocess.run(["tmux", "kill-session", "-t", session], check=False)


MAKERS = {
    "layout.png": lambda a: replay("layout.png", "broken_light", "ignore_light", 38.0, 45.0),
    "cone_bypass.png": lambda a: replay("cone_bypass.png", "cone", "opposite_lane", 40.0, None),
    **{
        f"sweeps/{n}.png": (lambda a, n=n: sweep(f"sweeps/{n}.png", a.workers))
        for n in ("broken_light", "cone", "left_lane", "pedestrian")
    },
    "console.png": lambda a: console("console.png"),
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="*", choices=tuple(FIGURES), help="just these figures")
    ap.add_argument("--stale", action="store_true", help="just the figures whose inputs changed")
    ap.add_argument("--workers", type=int, default=2, help="parallel sweep simulations")
    ap.add_argument(
        "--check", action="store_true", help="draw nothing; exit 1 when a figure is stale"
    )
    args = ap.parse_args()
    if args.check:
        old = stale()
        for n in old:
            print(
                f"stale: viz/{n} (inputs changed: {', '.join(FIGURES[n])}); run viz/make.py --only {n}"
            )
        sys.exit(1 if old else 0)
    names = args.only or (stale() if args.stale else list(FIGURES))
    recorded = json.loads(MANIFEST.read_text()) if MANIFEST.exists() else {}
    recorded = {k: v for k, v in recorded.items() if k in FIGURES}  # figures no longer made
    for n in names:
        t0 = time.monotonic()
        MAKERS[n](args)
        recorded[n] = {"inputs": FIGURES[n], "sha256": digest(FIGURES[n])}
        MANIFEST.write_text(json.dumps(dict(sorted(recorded.items())), indent=2) + "\n")
        print(f"viz/{n}: {time.monotonic() - t0:.1f} s")


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    main()
