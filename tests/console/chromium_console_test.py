#!/usr/bin/env python3
"""The operator's console in a real browser (issue 24): headless Chromium loads the page of an
accelerated `sistr run --console 0`, sees the scan and the pose change between two snapshots
(DOM text and screenshots), presses Stop through the page (its button, the confirmation
accepted), and the recording ends stopped by the operator with its samples kept.

Chromium is driven as chromium_devtools.py says. Exits 77 (ctest: skipped, by name) when Chromium
is absent, 1 on a failed check.
"""
import json
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from chromium_devtools import (SKIP, CheckFailed, DevTools, browser_test_arguments, check,
                               start_console_run, wait_for)


# What the page shows of the run: the scan's summary, the run time and every pose cell.
SNAPSHOT = """JSON.stringify({
  scan: document.getElementById('scan-summary').textContent,
  time: document.getElementById('run-time').textContent,
  state: document.getElementById('run-state').textContent,
  pose: [...document.querySelectorAll('#pose-rows td[id]')].map(e => e.textContent),
  links: document.getElementById('link-scans').textContent})"""


def paced_experiment(example, out_dir):
    """field_smoke.yaml with its first passes flown at a tenth of the speed: at 2000 Hz on the
    accelerated clock that is minutes of cycles, far longer than the browser needs."""
    text = example.read_text()
    text = text.replace("scene: ../scenes/", f"scene: {example.parent.parent / 'scenes'}/")
    text = re.sub(r"speed: 0\.([56])", r"speed: 0.0\1", text)
    path = out_dir / "field_smoke_paced.yaml"
    path.write_text(text)
    return path


def main():
    args = browser_test_arguments("--example")
    if args is None:
        return SKIP

    with tempfile.TemporaryDirectory(prefix="sistr-console-chromium-") as tmp:
        tmp = Path(tmp)
        experiment = paced_experiment(args.example, tmp)
        out = tmp / "rec"
        run, url, stderr_lines = start_console_run(
            [args.sistr, "run", str(experiment), "--out", str(out), "--no-store",
             "--rate", "2000", "--console", "0"])
        devtools = None
        try:
            check(url is not None, "sistr printed the console line")
            with open(tmp / "chromium.log", "w") as log:
                devtools = DevTools(args.chromium, tmp / "profile", log)
                devtools.open(url)
                wait_for(devtools, "document.readyState === 'complete' && "
                         "document.getElementById('scan-summary') !== null", "the page to load")
                wait_for(devtools,
                         "document.getElementById('scan-summary').textContent.startsWith('scan at')",
                         "the page's first scan")
                first = json.loads(devtools.evaluate(SNAPSHOT))
                first_png = devtools.screenshot(tmp / "first.png")
                time.sleep(0.5)  # ten events later, at 20 a second
                second = json.loads(devtools.evaluate(SNAPSHOT))
                second_png = devtools.screenshot(tmp / "second.png")
                print("first: ", first)
                print("second:", second)
                check(first["state"] == "running" and second["state"] == "running",
                      "both snapshots were taken while the run flew")
                check(first["scan"] != second["scan"], "the scan on the page changed")
                check(first["time"] != second["time"], "the run time on the page advanced")
                check(first["pose"] != second["pose"], "the pose on the page changed")
                check(first["links"] != second["links"], "the LMS link's scan count grew")
                check(first_png != second_png, "the two screenshots differ")

                dialogs = []

                def accept(params):
                    dialogs.append(params.get("message", ""))
                    devtools.call("Page.handleJavaScriptDialog", {"accept": True})

                devtools.on_event["Page.javascriptDialogOpening"] = accept
                devtools.evaluate("document.getElementById('stop-button').click()")
                check(len(dialogs) == 1 and dialogs[0].startswith("Stop the run?"),
                      f"Stop asked for a confirmation ({dialogs})")
                wait_for(devtools,
                         "document.getElementById('control-message').textContent === "
                         "'stop: accepted'", "the console to accept the stop")
            try:
                status = run.wait(timeout=60)
            except subprocess.TimeoutExpired:
                raise CheckFailed("the run did not end within 60 s of the stop")
            check(status == 4, f"sistr exited 4, as for Ctrl-C (got {status}: "
                               f"{''.join(stderr_lines)[-2000:]})")
            recording = json.loads((out / "recording.json").read_text())["run"]
            rows = sum(1 for _ in open(out / "gantry.csv")) - 1
            print(f"recording: status {recording['status']}, stopped_by "
                  f"{recording.get('stopped_by')}, {rows} gantry rows, cycles {recording['cycles']}")
            check(recording["status"] == "interrupted", "the recording says interrupted")
            check(recording.get("stopped_by") == "operator", "... stopped by the operator")
            check(rows >= 1000 and rows == recording["cycles"],
                  "every cycle until the stop was kept (at least the 0.5 s watched at 2000 Hz)")
            first_t = float(re.search(r"[\d.]+", first["time"]).group())
            check(rows / 2000.0 >= first_t, "the recording reaches past the first snapshot")
        except CheckFailed as failure:
            print("FAILED:", failure)
            return 1
        finally:
            if devtools:
                devtools.close()
            if run.poll() is None:
                run.kill()
                run.wait()
    return 0


if __name__ == "__main__":
    sys.exit(main())
