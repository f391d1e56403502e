"""A generated block of a Markdown file: the text between `<!-- NAME: ... -->` and
`<!-- end NAME -->`, held to what a command prints (check_key_table.py, check_outputs.py)."""


import subprocess


def printed(*command):
    """What a command prints (it must succeed)."""
    return subprocess.run(command, capture_output=True, text=True, check=True).stdout


def differs(path, name, text, command):
    """None when the block is `text` to the byte; else what is wrong, with the first line
    that differs."""
    doc = open(path, encoding="utf-8").read()
    start, end = doc.find(f"<!-- {name}:"), doc.find(f"<!-- end {name} -->")
    if start < 0 or end < 0:
        return f"{path} has no {name} block"
    block = doc[doc.index("\n", start) + 1:end]
    if block == text:
        return None
    out = f"{path}'s {name} differs from `{command}`; paste its output between the markers"
    for a, b in zip(block.splitlines(), text.splitlines()):
        if a != b:
            return f"{out}\ndocs:   {a}\nedem:   {b}"
    return out
