"""`snakemake --report` without a network: Debian's Snakemake 7.21 downloads the report's
JavaScript, CSS and licence texts from CDNs while it writes report.html. This runs
Snakemake's own command line with those downloads answered by empty text, so the test
can check what the workflow puts in the report (every figure, its caption and category)
on a machine with no network. Usage: offline_report.py SNAKEMAKE-ARGS..."""

import sys

import requests


class _Empty:
    status_code = requests.codes.ok
    text = ""
    content = b""


def _get(url, *args, **kwargs):
    return _Empty()


requests.get = _get

import snakemake

sys.argv[0] = "snakemake"
snakemake.main()
