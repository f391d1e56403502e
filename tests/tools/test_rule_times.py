"""tools/rule_times.py: --help answers; without a log it reads the newest log that ran a
job (not a newer dry run's), names it and sums its rules' job-seconds.
    /usr/bin/python3 tests/tools/test_rule_times.py"""

import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

TOOL = Path(__file__).resolve().parents[2] / "tools" / "rule_times.py"

RAN = """Building DAG of jobs...
[Thu Dec 24 10:00:00 2026]
rule run_scene:
    output: results/a/summary.json
    jobid: 3
[Thu Dec 24 10:00:30 2026]
Finished job 3.
[Thu Dec 24 10:00:30 2026]
localrule all:
    jobid: 0
[Thu Dec 24 10:00:40 2026]
Finished job 0.
"""
DRY = """Building DAG of jobs...
rule run_scene:
    jobid: 3
This was a dry-run (flag -n). The order of jobs does not reflect the order of execution.
"""


class RuleTimes(unittest.TestCase):
    def run_tool(self, cwd, *args):
        return subprocess.run([sys.executable, str(TOOL), *args], cwd=cwd,
                              capture_output=True, text=True)

    def test_help(self):
        r = self.run_tool(".", "--help")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("usage:", r.stdout)

    def test_reads_the_newest_log_that_ran_jobs(self):
        with tempfile.TemporaryDirectory() as tmp:
            logs = Path(tmp) / ".snakemake" / "log"
            logs.mkdir(parents=True)
            (logs / "2026-12-24T100000.000000.snakemake.log").write_text(RAN)
            (logs / "2026-12-24T110000.000000.snakemake.log").write_text(DRY)
            r = self.run_tool(tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            first, *rows = r.stdout.splitlines()
            self.assertIn("2026-12-24T100000", first)
            self.assertIn("0.7 min wall", first)
            run_scene = next(x for x in rows if x.startswith("run_scene"))
            self.assertEqual(run_scene.split()[1:3], ["1", "30"])

    def test_no_log_that_ran_is_a_message(self):
        with tempfile.TemporaryDirectory() as tmp:
            logs = Path(tmp) / ".snakemake" / "log"
            logs.mkdir(parents=True)
            (logs / "2026-12-24T110000.000000.snakemake.log").write_text(DRY)
            r = self.run_tool(tmp)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("no Snakemake log here ran a job", r.stderr)
            self.assertNotIn("Traceback", r.stderr)


if __name__ == "__main__":
    unittest.main()
