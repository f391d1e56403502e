#!/usr/bin/env python3
"""The scene reference's (docs/scene-reference.md) table of the laws' parameters is `edem
keys`'s, to the byte: a law's
declaration (model/laws/) and what the reference says of it cannot drift apart.
Usage: check_key_table.py EDEM docs/scene-reference.md"""
import subprocess
import sys


def main():
    edem, readme = sys.argv[1], sys.argv[2]
    table = subprocess.run([edem, "keys"], capture_output=True, text=True, check=True).stdout
    text = open(readme, encoding="utf-8").read()
    start = text.find("<!-- key-table:")
    end = text.find("<!-- end key-table -->")
    if start < 0 or end < 0:
        print(f"{readme} has no key-table block")
        return 1
    block = text[text.index("\n", start) + 1:end]
    if block != table:
        print(f"{readme}'s key table differs from `edem keys`; paste its output between the markers")
        for a, b in zip(block.splitlines(), table.splitlines()):
            if a != b:
                print("docs:  ", a)
                print("edem:  ", b)
                break
        return 1
    rows = [line for line in table.splitlines()[2:] if line.startswith("| `")]
    print(f"{len(rows)} keys, as in {readme}")
    return 0 if rows else 1


if __name__ == "__main__":
    sys.exit(main())
