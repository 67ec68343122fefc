"""Screenshot a recording in the native Rerun viewer, headless (Mesa software Vulkan is enough).

    .venv/bin/python viz/screenshot.py [FILE.rrd] [--at SECONDS] [--out viz/layout.png]

Without FILE, records broken_light/ignore_light (45 s) first. Needs `mesa-vulkan-drivers` on a
machine without a GPU. The viewer binds 127.0.0.1 only and is stopped at the end.
"""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import tempfile
import time
from pathlib import Path

from flexsim.record import recording as record
def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file", nargs="?", help="an .rrd (default: record broken_light/ignore_light)")
    ap.add_argument("--at", type=float, default=38.0, help="sim_time shown (s)")
    ap.add_argument("--out", default=str(Path(__file__).with_name("layout.png")))
    ap.add_argument("--port", type=int, default=9911)
    ap.add_argument("--size", default="1600x1000")
    args = ap.parse_args()

    tmp = tempfile.TemporaryDirectory()
    rrd = args.file
    if rrd is None:
        from flexsim.harness import loop, scenario
        s = scenario.get("broken_light")
        rrd = str(
            record.save_rrd(
                loop.run(s, s.case("ignore_light"), duration_s=45).trace,
                Path(tmp.name) / "broken_light.rrd",
            )
        )
    from rerun.experimental import ViewerClient

    viewer = subprocess.Popen(
        [
            record.rerun_executable(),
            "--headless",
            "--bind",
            "127.0.0.1",
            "--port",
            str(args.port),
            "--window-size",
            args.size,
            rrd,
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,  # `rerun` is a wrapper around the viewer binary: stop both
    )
    try:
        client = None
        for _ in range(60):
            try:
                client = ViewerClient.connect(f"rerun+http://127.0.0.1:{args.port}/proxy")
                break
            except Exception:  # noqa: BLE001 - whatever the client raises while the viewer starts
                time.sleep(0.5)
        if client is None:
            raise SystemExit("the headless viewer did not come up")
        time.sleep(2.0)  # let it load the file
        client.set_time(record.TIMELINE, duration=args.at, play_state="paused")
        time.sleep(1.0)
        client.save_screenshot(args.out)
        print(f"wrote {args.out}")
    finally:
        os.killpg(viewer.pid, signal.SIGTERM)
        viewer.wait(timeout=10)
        tmp.cleanup()


if __name__ == "__main__":
    main()
