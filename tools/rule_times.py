#!/usr/bin/env python3
"""Where a Snakemake run's time goes, per rule: job-seconds (the sum of its jobs' wall
times), jobs, and the longest job, from Snakemake's own log (.snakemake/log/*.log), sorted
by job-seconds, with the run's wall time. Without LOG, the newest log of a run that
finished a job (a dry run, --lint or a run with nothing to do writes a log too); the
first line names the log read.
    tools/rule_times.py [LOG]"""

import argparse
import re
import sys
from collections import defaultdict
from datetime import datetime
from pathlib import Path

STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")


def parse(lines):
    now = first = last = None
    rule, started, done = None, {}, defaultdict(list)
    for line in lines:
        line = line.rstrip("\n")
        if m := STAMP.match(line):
            now = datetime.strptime(m[1], "%a %b %d %H:%M:%S %Y")
            first = first or now
            last = now
        elif m := re.match(r"^(?:local)?(?:checkpoint|rule) (\w+):$", line):
            rule = m[1]
        elif (m := re.match(r"^\s+jobid: (\d+)$", line)) and rule:
            started[m[1]] = (rule, now)
            rule = None
        elif (m := re.match(r"^Finished job (\d+)\.$", line)) and m[1] in started:
            name, t0 = started.pop(m[1])
            done[name].append((now - t0).total_seconds())
    return done, (last - first).total_seconds() if first else 0.0


def newest_with_jobs(folder=Path(".snakemake/log")):
    """The newest Snakemake log in `folder` that finished a job, or None."""
    for log in sorted(folder.glob("*.snakemake.log"), reverse=True):
        if re.search(r"^Finished job \d+\.$", log.read_text(errors="replace"), re.M):
            return log
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log", nargs="?", type=Path,
                    help="a .snakemake/log/*.snakemake.log (default: the newest that ran jobs)")
    args = ap.parse_args()
    log = args.log
    if log is None:
        log = newest_with_jobs()
        if log is None:
            sys.exit("rule_times: no Snakemake log here ran a job (.snakemake/log/): give LOG")
    elif not log.is_file():
        sys.exit(f"rule_times: no such log {log}")
    done, wall = parse(log.read_text().splitlines())
    total = sum(sum(v) for v in done.values())
    print(f"{log}: {wall / 60:.1f} min wall, {total / 60:.1f} job-min")
    print(f"{'rule':32s} {'jobs':>5s} {'job-s':>8s} {'share':>6s} {'longest s':>9s}")
    for name, times in sorted(done.items(), key=lambda kv: -sum(kv[1])):
        print(f"{name:32s} {len(times):5d} {sum(times):8.0f} {sum(times) / max(total, 1):6.1%} "
              f"{max(times):9.0f}")


if __name__ == "__main__":
    main()
