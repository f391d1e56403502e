#!/usr/bin/env python3
"""The scene reference's (docs/scene-reference.md) table of the laws' parameters is `edem
keys`'s, to the byte: a law's
declaration (model/laws/) and what the reference says of it cannot drift apart.
Usage: check_key_table.py EDEM docs/scene-reference.md"""
import sys

from doc_block import differs, printed


def main():
    edem, readme = sys.argv[1], sys.argv[2]
    table = printed(edem, "keys")
    wrong = differs(readme, "key-table", table, "edem keys")
    if wrong:
        print(wrong)
        return 1
    rows = [line for line in table.splitlines()[2:] if line.startswith("| `")]
    print(f"{len(rows)} keys, as in {readme}")
    return 0 if rows else 1


if __name__ == "__main__":
    sys.exit(main())
