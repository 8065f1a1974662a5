#!/usr/bin/env python3
"""The operator's console in a real browser (issue 24): headless Chromium loads the page of an
accelerated `sistr run --console 0`, sees the scan and the pose change between two snapshots
(DOM text and screenshots), presses Stop through the page (its button, the confirmation
accepted), and the recording ends stopped by the operator with its samples kept.

Chromium is driven over its DevTools protocol on --remote-debugging-pipe (JSON messages ended by
NUL, commands on fd 3, answers and events on fd 4), with Python's standard library only. Exits
77 (ctest: skipped, by name) when Chromium is absent, 1 on a failed check.
"""
import argparse
import base64
import fcntl
import json
import os
import re
import select
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

SKIP = 77
CONSOLE_LINE = re.compile(r"^console: (http://127\.0\.0\.1:\d+/\?token=[0-9a-f]{32})$")


class CheckFailed(Exception):
    pass


def check(condition, what):
    if not condition:
        raise CheckFailed(what)
    print("ok:", what)


class DevTools:
    """One headless Chromium and its DevTools pipe; one page target attached (flat sessions)."""

    def __init__(self, chromium, profile, log):
        to_browser = os.pipe()
        from_browser = os.pipe()

        def on_fds_3_and_4():
            # Moved above 10 first: a pipe's own fd may be 3 or 4, and dup2 onto itself would
            # leave it close-on-exec.
            read_end = fcntl.fcntl(to_browser[0], fcntl.F_DUPFD, 10)
            write_end = fcntl.fcntl(from_browser[1], fcntl.F_DUPFD, 10)
            os.dup2(read_end, 3)
            os.dup2(write_end, 4)

        self.process = subprocess.Popen(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--window-size=1200,1400", "--user-data-dir=" + str(profile),
             "--remote-debugging-pipe", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=log, stderr=log, close_fds=False,
            preexec_fn=on_fds_3_and_4)
        os.close(to_browser[0])
        os.close(from_browser[1])
        self.commands = to_browser[1]
        self.answers = from_browser[0]
        self.buffer = b""
        self.next_id = 0
        self.session = None
        self.on_event = {}  # method -> handler(params)
        self.answered = {}  # id -> message, read while waiting for another

    def _message(self, deadline):
        while b"\0" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.answers], [], [], left)[0]:
                raise CheckFailed("Chromium did not answer in time")
            chunk = os.read(self.answers, 1 << 20)
            if not chunk:
                raise CheckFailed("Chromium closed its DevTools pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, timeout_s=30.0, browser=False):
        self.next_id += 1
        command = {"id": self.next_id, "method": method, "params": params or {}}
        if self.session and not browser:
            command["sessionId"] = self.session
        os.write(self.commands, json.dumps(command).encode() + b"\0")
        waiting_for = self.next_id
        deadline = time.monotonic() + timeout_s
        # A handler may call in turn (a dialog answered while an evaluate waits on it): answers
        # to others are kept for them.
        while waiting_for not in self.answered:
            message = self._message(deadline)
            if "method" in message:
                handler = self.on_event.get(message["method"])
                if handler:
                    handler(message.get("params", {}))
            elif "id" in message:
                self.answered[message["id"]] = message
        message = self.answered.pop(waiting_for)
        if "error" in message:
            raise CheckFailed(f"{method}: {message['error']}")
        return message.get("result", {})

    def open(self, url):
        target = self.call("Target.createTarget", {"url": url})["targetId"]
        self.session = self.call("Target.attachToTarget",
                                 {"targetId": target, "flatten": True})["sessionId"]
        self.call("Page.enable")
        self.call("Runtime.enable")

    def evaluate(self, expression, timeout_s=30.0):
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                "awaitPromise": True, "userGesture": True},
                           timeout_s)
        if "exceptionDetails" in result:
            raise CheckFailed(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def screenshot(self, path):
        data = base64.b64decode(self.call("Page.captureScreenshot", {"format": "png"})["data"])
        path.write_bytes(data)
        return data

    def close(self):
        try:
            self.call("Browser.close", timeout_s=10.0, browser=True)
        except CheckFailed:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()


# What the page shows of the run: the scan's summary, the run time and every pose cell.
SNAPSHOT = """JSON.stringify({
  scan: document.getElementById('scan-summary').textContent,
  time: document.getElementById('run-time').textContent,
  state: document.getElementById('run-state').textContent,
  pose: [...document.querySelectorAll('#pose-rows td[id]')].map(e => e.textContent),
  links: document.getElementById('link-scans').textContent})"""


def wait_for(devtools, expression, what, timeout_s=30.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if devtools.evaluate(expression):
            return
        time.sleep(0.05)  # polling a live page, not synchronising
    raise CheckFailed(f"timed out waiting for {what}")


def paced_experiment(example, out_dir):
    """field_smoke.yaml with its first passes flown at a tenth of the speed: at 2000 Hz on the
    accelerated clock that is minutes of cycles, far longer than the browser needs."""
    text = example.read_text()
    text = text.replace("scene: ../scenes/", f"scene: {example.parent.parent / 'scenes'}/")
    text = re.sub(r"speed: 0\.([56])", r"speed: 0.0\1", text)
    path = out_dir / "field_smoke_paced.yaml"
    path.write_text(text)
    return path


def drain(stream, lines):
    for line in stream:
        lines.append(line)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--sistr", required=True)
    parser.add_argument("--example", required=True, type=Path)
    parser.add_argument("--chromium", default="/usr/bin/chromium")
    args = parser.parse_args()
    if not os.access(args.chromium, os.X_OK):
        print(f"SKIP: {args.chromium} is absent: scripts/setup.sh installs Debian's chromium")
        return SKIP

    with tempfile.TemporaryDirectory(prefix="sistr-console-chromium-") as tmp:
        tmp = Path(tmp)
        experiment = paced_experiment(args.example, tmp)
        out = tmp / "rec"
        run = subprocess.Popen(
            [args.sistr, "run", str(experiment), "--out", str(out), "--no-store",
             "--rate", "2000", "--console", "0"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        url = None
        for _ in range(20):
            line = run.stdout.readline().rstrip("\n")
            match = CONSOLE_LINE.match(line)
            if match:
                url = match.group(1)
                break
        stdout_lines, stderr_lines = [], []
        # The run prints progress lines: read them, or its pipe fills and it waits.
        for stream, lines in ((run.stdout, stdout_lines), (run.stderr, stderr_lines)):
            threading.Thread(target=drain, args=(stream, lines), daemon=True).start()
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
