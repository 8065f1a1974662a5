#!/usr/bin/env python3
"""Runs `sistr diagnose` on every recording of the truth catalogue and checks each result.

Generates the catalogue (or with --set held-out the held-out set) into WORK (unless
--no-generate), runs
`SISTR diagnose WORK/NAME --json WORK/NAME.diagnosis.json` for each case, checks it against
WORK/answers/NAME.json with check_diagnosis.py, prints each case's table and a summary
(case, hidden, found, parameters, verdict), the pass rate and each failure with its reason, and
exits 1 if any case fails that --known-failures does not list.

Usage: run_all.py --sistr PATH_TO_SISTR --work DIR [--set tuning|held-out] [--case NAME ...]
                  [--no-generate] [--timeout SECONDS] [--jobs N] [--quiet]
                  [--known-failures FILE]
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_diagnosis  # noqa: E402


def run_case(sistr, work, name, timeout_s):
    """(diagnosis or None, error text)."""
    out = os.path.join(work, name + ".diagnosis.json")
    if os.path.exists(out):
        os.remove(out)
    try:
        result = subprocess.run([sistr, "diagnose", os.path.join(work, name), "--json", out],
                                capture_output=True, text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        return None, f"timed out after {timeout_s} s"
    if result.returncode != 0:
        return None, f"exit {result.returncode}: {(result.stderr or result.stdout).strip()[-300:]}"
    try:
        return json.load(open(out)), ""
    except (OSError, json.JSONDecodeError) as e:
        return None, f"no readable {out}: {e}"


def _found_text(diagnosis):
    """The named effects, empirical terms with their variable, unexplained regions' strongest
    correlates."""
    parts = []
    for e in diagnosis.get("effects") or []:
        name = e.get("name", "?")
        if name == "empirical":
            name += f"({(e.get('params') or {}).get('variable')})"
        parts.append(name)
    found = " + ".join(parts) or "-"
    unexplained = diagnosis.get("unexplained") or []
    if unexplained:
        strongest = [check_diagnosis._strongest(u) or "?" for u in unexplained]
        found += f"; unexplained {len(unexplained)} ({','.join(strongest)})"
    return found


def failure_reason(rows, error):
    """One line: the items that failed."""
    if error:
        return error
    return "; ".join(f"{r[0]} {r[1]}: expected {r[2]}, found {r[3]}" for r in rows
                     if r[5] == "FAIL")


def outside_line(outside_rows):
    """The cases hiding physics outside the table: how many named none of the twelve for it,
    were covered by empirical or unexplained, pointed at an expected variable."""
    def share(test):
        return sum(bool(rows) and test(rows) for rows in outside_rows)

    def all_ok(rows, item):
        return all(r[5] == "ok" for r in rows if r[1] == item)

    n = len(outside_rows)
    return (f"outside the table ({n} cases): no extra named effect {share(lambda r: all_ok(r, 'extra'))}/{n}, "
            f"covered {share(lambda r: all_ok(r, 'covered'))}/{n}, "
            f"expected variable {share(lambda r: all_ok(r, 'variable'))}/{n}")


def summary_row(answer, diagnosis, rows, ok, error):
    hidden = " + ".join([e["name"] for e in answer["effects"]]
                        + ["outside:" + o["name"] for o in answer.get("outside", [])]) or "-"
    if diagnosis is None:
        return answer["case"], hidden, error, "", "FAIL"
    found = _found_text(diagnosis)
    n_params = sum(len(e["tolerance"]) for e in answer["effects"])
    good = sum(r[5] == "ok" for r in rows
               if r[1] not in ("format", "mismatch", "named", "region", "extra", "unexplained",
                                 "covered", "variable"))
    return answer["case"], hidden, found, f"{good}/{n_params}", "pass" if ok else "FAIL"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sistr", required=True, help="the sistr executable")
    parser.add_argument("--work", required=True, help="directory for recordings and results")
    parser.add_argument("--set", choices=("tuning", "held-out"), default="tuning",
                        help="the tuning catalogue (default) or the held-out set")
    parser.add_argument("--case", action="append", default=[])
    parser.add_argument("--no-generate", action="store_true")
    parser.add_argument("--timeout", type=float, default=900.0, help="per case, seconds")
    parser.add_argument("--quiet", action="store_true", help="summary only")
    parser.add_argument("--jobs", type=int, default=1, help="cases diagnosed at once")
    parser.add_argument("--known-failures", help="a file of case names (one per line, '#' comments) "
                        "that are known to fail: they are reported but do not fail the run")
    args = parser.parse_args()
    if not args.no_generate:
        select = sum((["--case", n] for n in args.case), []) or ["--all"]
        subprocess.run([sys.executable, os.path.join(HERE, "truth_generator.py"), "--out",
                        args.work, "--set", args.set, *select], check=True,
                       stdout=subprocess.DEVNULL)
    answers_dir = os.path.join(args.work, "answers")
    names = args.case or sorted(f[:-5] for f in os.listdir(answers_dir) if f.endswith(".json"))
    known = set()
    if args.known_failures:
        for line in open(args.known_failures):
            line = line.split("#")[0].strip()
            if line:
                known.add(line)
    import concurrent.futures
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(lambda n: run_case(args.sistr, args.work, n, args.timeout), names))
    summary, reasons, outside_rows = [], {}, []
    for name, (diagnosis, error) in zip(names, results):
        answer = json.load(open(os.path.join(answers_dir, name + ".json")))
        ok, rows = (check_diagnosis.check(answer, diagnosis) if diagnosis is not None
                    else (False, []))
        if not args.quiet:
            if diagnosis is None:
                print(f"== {name}: FAIL ({error})")
            else:
                check_diagnosis.print_table(name, rows, ok)
        summary.append(summary_row(answer, diagnosis, rows, ok, error))
        if not ok:
            reasons[name] = failure_reason(rows, error)
        if answer.get("outside"):
            outside_rows.append(rows)
    header = ("case", "hidden", "found", "params", "verdict")
    widths = [max(len(str(r[k])) for r in summary + [header]) for k in range(5)]
    print()
    for r in [header] + summary:
        print("  ".join(str(v).ljust(w) for v, w in zip(r, widths)).rstrip())
    failed = [r[0] for r in summary if r[4] != "pass"]
    print(f"{args.set}: {len(summary) - len(failed)}/{len(summary)} cases pass "
          f"({100.0 * (len(summary) - len(failed)) / max(1, len(summary)):.0f} %)")
    if outside_rows:
        print(outside_line(outside_rows))
    for n in failed:
        print(f"  FAIL {n}{' (known)' if n in known else ''}: {reasons.get(n, '')}")
    unexpected = [n for n in failed if n not in known]
    for n in sorted(known - set(failed)):
        if n in names:
            print(f"known failure {n} now passes: take it off the list")
    if known & set(failed):
        print("known failures: " + ", ".join(sorted(known & set(failed))))
    if unexpected:
        print("unexpected failures: " + ", ".join(unexpected))
    return 1 if unexpected else 0


if __name__ == "__main__":
    sys.exit(main())
