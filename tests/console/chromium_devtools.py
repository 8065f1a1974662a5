"""Headless Chromium driven over its DevTools protocol on --remote-debugging-pipe (JSON messages
ended by NUL, commands on fd 3, answers and events on fd 4), with Python's standard library only:
what the browser tests of the operator's console (chromium_console_test.py for one experiment,
chromium_campaign_test.py for a campaign) share.
"""
import argparse
import base64
import fcntl
import json
import os
import re
import select
import subprocess
import threading
import time
from pathlib import Path

SKIP = 77  # ctest: skipped, by name (SKIP_RETURN_CODE), when Chromium is absent
CONSOLE_LINE = re.compile(r"^console: (http://127\.0\.0\.1:\d+/\?token=[0-9a-f]{32})$")


def browser_test_arguments(input_option):
    """A browser test's command line: --sistr, the test's one input (`input_option`, a path) and
    --chromium. None, after saying why, when Chromium is absent (the test then exits SKIP)."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--sistr", required=True)
    parser.add_argument(input_option, required=True, type=Path)
    parser.add_argument("--chromium", default="/usr/bin/chromium")
    args = parser.parse_args()
    if not os.access(args.chromium, os.X_OK):
        print(f"SKIP: {args.chromium} is absent: scripts/setup.sh installs Debian's chromium")
        return None
    return args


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


def wait_for(devtools, expression, what, timeout_s=30.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if devtools.evaluate(expression):
            return
        time.sleep(0.05)  # polling a live page, not synchronising
    raise CheckFailed(f"timed out waiting for {what}")


def _drain(stream, lines):
    for line in stream:
        lines.append(line)


def start_console_run(command):
    """Starts `sistr run ... --console 0` and reads its console line: (process, url or None,
    stderr lines). Its output is read on from then on, or its pipes fill and it waits."""
    run = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    url = None
    for _ in range(20):
        match = CONSOLE_LINE.match(run.stdout.readline().rstrip("\n"))
        if match:
            url = match.group(1)
            break
    stdout_lines, stderr_lines = [], []
    for stream, lines in ((run.stdout, stdout_lines), (run.stderr, stderr_lines)):
        threading.Thread(target=_drain, args=(stream, lines), daemon=True).start()
    return run, url, stderr_lines
