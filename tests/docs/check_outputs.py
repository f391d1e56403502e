#!/usr/bin/env python3
"""The output tables' schema as the solver declares it (solver/io/output_tables.cpp) is what
the readers take: python/edem/outputs.json is `edem outputs --json` to the byte, and the
scene reference's (docs/scene-reference.md) table of the outputs' columns is `edem
outputs`'s.
Usage: check_outputs.py EDEM python/edem/outputs.json docs/scene-reference.md"""
import sys

from doc_block import differs, printed


def main():
    edem, schema, reference = sys.argv[1:4]
    if open(schema, encoding="utf-8").read() != printed(edem, "outputs", "--json"):
        print(f"{schema} differs from `edem outputs --json`: regenerate it "
              f"(edem outputs --json > {schema})")
        return 1
    table = printed(edem, "outputs")
    wrong = differs(reference, "output-table", table, "edem outputs")
    if wrong:
        print(wrong)
        return 1
    rows = [line for line in table.splitlines()[2:] if line.startswith("| ")]
    print(f"{len(rows)} columns, as in {schema} and {reference}")
    return 0 if rows else 1


if __name__ == "__main__":
    sys.exit(main())
