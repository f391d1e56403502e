#!/usr/bin/env python3
"""The AVX2 and AVX-512 units (solver/engine/simd/) are compiled with -mavx2 and -mavx512f;
the rest of the program for the baseline x86-64. An inline function that unit emits out of
line, shared by name with another unit (a law instantiated on doubles, an Eigen or std helper), could be the
copy the linker keeps, and the baseline code would then run AVX2 instructions on a
processor without them. So the unit may define, with external linkage, only its entry
points (edem::simd::*_avx2, *_avx512, avx2_available and avx512_available): no weak,
unique or other global symbol.
The one exception is the compiler's DW.ref.<personality> word (a pointer the unwind tables
use, emitted by every unit that can throw, e.g. under the sanitizers): it holds data, no
code, so whichever copy the linker keeps is the same eight bytes.
Usage: check_avx2_symbols.py OBJECT..."""
import re
import subprocess
import sys

ENTRY = re.compile(r"^edem::simd::([a-z0-9_]+_avx(2|512)|avx(2|512)_available)\(")
UNWIND_WORD = re.compile(r"^DW\.ref\.__gxx_personality_v0$")


def main():
    problems, entries = [], 0
    for obj in sys.argv[1:]:
        out = subprocess.run(["nm", "-C", "--defined-only", obj], capture_output=True, text=True,
                             check=True).stdout
        for line in out.splitlines():
            parts = line.split(maxsplit=2)
            if len(parts) < 3:
                continue
            kind, name = parts[1], parts[2]
            if kind in "tdbrn":  # internal linkage: no other unit can bind to it
                continue
            if kind == "T" and ENTRY.match(name):
                entries += 1
                continue
            if kind in "VW" and UNWIND_WORD.match(name):
                continue
            problems.append(f"{obj}: {kind} {name}")
    for p in problems:
        print("external symbol other than an entry point:", p)
    print(f"{entries} entry points, {len(problems)} other external symbols")
    return 1 if problems or entries == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
