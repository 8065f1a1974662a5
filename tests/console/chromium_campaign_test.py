#!/usr/bin/env python3
"""The campaign console in a real browser (issue 24): headless Chromium loads the page of
`sistr run CAMPAIGN --console 0 --console-linger S` (data/browsed_campaign.yaml: four runs of a
few seconds each on the wall clock) and checks, through the page's DOM only, that every run is
listed with its swept value, seed and status; that each status moves pending, running, completed
as the runs fly (the row flying drawn in bold); that a finished run's report link resolves while
a later run flies, and every run's at the end (200, HTML, that run's report); and that once the
campaign ends the page links to the campaign's page, /campaign/report/campaign.html, which
resolves to DIR/report/campaign.html byte for byte.

Chromium is driven as chromium_devtools.py says. Exits 77 (ctest: skipped, by name) when Chromium
is absent, 1 on a failed check.
"""
import json
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

from chromium_devtools import (SKIP, CheckFailed, DevTools, browser_test_arguments, check,
                               start_console_run, wait_for)

RUNS = ["browsed-001", "browsed-002", "browsed-003", "browsed-004"]
SWEPT = ["obscurant={type: none}", "obscurant={type: uniform, visibility_m: 30}",
         "obscurant={type: uniform, visibility_m: 15}", "obscurant={type: uniform, visibility_m: 5}"]

# Keeps, in the page, every status each row of the campaign table has shown, repeats folded, and
# the font weight of each row drawn as the one flying: the table is rebuilt on each change, so a
# MutationObserver sees every state the operator saw, however briefly, with no polling between.
RECORD_ROWS = """(() => {
  window.rowsSeen = {};
  window.flyingWeights = [];
  const record = () => {
    for (const row of document.querySelectorAll('#campaign-rows tr')) {
      const [name, , , status] = [...row.cells].map((c) => c.textContent);
      const seen = (window.rowsSeen[name] ??= []);
      if (seen[seen.length - 1] !== status) seen.push(status);
      if (status === 'running') window.flyingWeights.push(getComputedStyle(row).fontWeight);
    }
  };
  new MutationObserver(record).observe(document.getElementById('campaign-rows'),
                                       {childList: true});
  record();
  return true;
})()"""

TABLE = """JSON.stringify({
  shown: !document.getElementById('campaign').hidden,
  name: document.getElementById('campaign-name').textContent,
  state: document.getElementById('campaign-state').textContent,
  rows: [...document.querySelectorAll('#campaign-rows tr')].map((row) => ({
    cells: [...row.cells].slice(0, 4).map((c) => c.textContent),
    report: row.cells[4].querySelector('a')?.getAttribute('href') ?? null})),
  page: document.querySelector('#campaign-page a')?.getAttribute('href') ?? null})"""


def fetch_link(devtools, selector):
    """Follows the page's own link `selector` as the browser resolves it, with the run's token
    from the page's address: its status, content type and body."""
    return json.loads(devtools.evaluate(f"""(async () => {{
      const a = document.querySelector({json.dumps(selector)});
      const token = new URLSearchParams(location.search).get('token');
      const res = await fetch(a.href, {{headers: {{'X-Sistr-Token': token}}}});
      return JSON.stringify({{status: res.status, type: res.headers.get('Content-Type'),
                             body: await res.text()}});
    }})()"""))


def check_report(devtools, row, name):
    report = fetch_link(devtools, f"#campaign-rows tr:nth-child({row + 1}) td:nth-child(5) a")
    check(report["status"] == 200 and report["type"] == "text/html; charset=utf-8",
          f"{name}'s report link resolves: 200, HTML (got {report['status']}, {report['type']})")
    check(report["body"].lstrip().lower().startswith("<!doctype html") and name in report["body"],
          f"... to {name}'s own report page")


def main():
    args = browser_test_arguments("--campaign")
    if args is None:
        return SKIP

    with tempfile.TemporaryDirectory(prefix="sistr-campaign-chromium-") as tmp:
        tmp = Path(tmp)
        out = tmp / "out"
        log = open(tmp / "chromium.log", "w")
        # The browser first, so that its start-up is over before the first run flies.
        devtools = DevTools(args.chromium, tmp / "profile", log)
        devtools.call("Browser.getVersion", timeout_s=60.0, browser=True)
        run, url, stderr_lines = start_console_run(
            [args.sistr, "run", str(args.campaign), "--out", str(out), "--clock", "wall",
             "--no-store", "--console", "0", "--console-linger", "20"])
        try:
            check(url is not None, "sistr printed one console line for the campaign")
            devtools.open(url)
            wait_for(devtools, "document.readyState === 'complete' && "
                     "document.querySelectorAll('#campaign-rows tr').length > 0",
                     "the page to list the campaign")
            devtools.evaluate(RECORD_ROWS)
            table = json.loads(devtools.evaluate(TABLE))
            print("first:", table)
            check(table["shown"] and table["name"] == "browsed", "the campaign table is shown")
            check([r["cells"][:3] for r in table["rows"]] ==
                  [[name, swept, "1"] for name, swept in zip(RUNS, SWEPT)],
                  "every run is listed, in order, with its swept value and seed")
            check(table["rows"][-1]["cells"][3] == "pending" and table["page"] is None,
                  "the last run waits its turn, and no campaign page is linked yet")

            # A finished run's report, followed while a later run flies.
            wait_for(devtools, "[...document.querySelectorAll('#campaign-rows tr')].some("
                     "(row) => row.cells[3].textContent === 'running' && "
                     "row.previousElementSibling?.cells[4].querySelector('a'))",
                     "a run flying after one whose report is linked", timeout_s=60)
            flying = json.loads(devtools.evaluate(TABLE))
            done = next(i for i, r in enumerate(flying["rows"]) if r["report"])
            check(not flying["state"].startswith("ended"), "the campaign is still flying")
            check(flying["rows"][done]["report"] ==
                  f"/runs/{RUNS[done]}/report/report.html",
                  f"{RUNS[done]}'s row links its report ({flying['rows'][done]['report']})")
            check_report(devtools, done, RUNS[done])

            wait_for(devtools, "document.querySelector('#campaign-page a') !== null",
                     "the link to the campaign's page", timeout_s=60)
            final = json.loads(devtools.evaluate(TABLE))
            seen = json.loads(devtools.evaluate("JSON.stringify(window.rowsSeen)"))
            weights = json.loads(devtools.evaluate("JSON.stringify(window.flyingWeights)"))
            print("final:", final)
            print("statuses seen:", seen)
            check(final["state"] == f"ended, {len(RUNS)} of {len(RUNS)} runs done",
                  f"the campaign is shown ended ({final['state']})")
            # A run already flying or done when the page opened is seen from there on; the
            # page opens during the first run or so, so at least two are seen from the start.
            whole = ["pending", "running", "completed"]
            for name in RUNS:
                shown = seen.get(name, [])
                in_order = bool(shown) and shown[0] in whole and \
                    shown == whole[whole.index(shown[0]):]
                check(in_order, f"{name} was shown {', '.join(shown)}: in order, ending completed")
            watched = [name for name in RUNS if seen[name][0] == "pending"]
            check(len(watched) >= 2,
                  f"{len(watched)} runs were seen pending, running, then completed (at least two)")
            check(weights and all(w in ("bold", "700") for w in weights),
                  "the run flying is drawn in bold")
            for row, name in enumerate(RUNS):
                check_report(devtools, row, name)

            check(final["page"] == "/campaign/report/campaign.html",
                  f"the page links the campaign's page ({final['page']})")
            page = fetch_link(devtools, "#campaign-page a")
            on_disk = (out / "report" / "campaign.html").read_text()
            check(page["status"] == 200 and page["type"] == "text/html; charset=utf-8",
                  f"the campaign page's link resolves: 200, HTML ({page['status']})")
            check(page["body"] == on_disk, "... to DIR/report/campaign.html, byte for byte")

            run.send_signal(signal.SIGINT)  # ends the linger
            try:
                status = run.wait(timeout=20)
            except subprocess.TimeoutExpired:
                raise CheckFailed("the console did not end within 20 s of a Ctrl-C")
            check(status == 0, f"the campaign exited 0 (got {status}: "
                               f"{''.join(stderr_lines)[-2000:]})")
        except CheckFailed as failure:
            print("FAILED:", failure)
            print("sistr's stderr:", "".join(stderr_lines)[-3000:])
            return 1
        finally:
            devtools.close()
            log.close()
            if run.poll() is None:
                run.kill()
                run.wait()
    return 0


if __name__ == "__main__":
    sys.exit(main())
