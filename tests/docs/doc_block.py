"""A generated block of a Markdown file: the text between `<!-- NAME: ... -->` and
`<!-- end NAME -->`, held to what a command prints (check_key_table.py, check_outputs.py)."""


def differs(path, name, printed, command):
    """None when the block is `printed` to the byte; else what is wrong, with the first line
    that differs."""
    text = open(path, encoding="utf-8").read()
    start, end = text.find(f"<!-- {name}:"), text.find(f"<!-- end {name} -->")
    if start < 0 or end < 0:
        return f"{path} has no {name} block"
    block = text[text.index("\n", start) + 1:end]
    if block == printed:
        return None
    out = f"{path}'s {name} differs from `{command}`; paste its output between the markers"
    for a, b in zip(block.splitlines(), printed.splitlines()):
        if a != b:
            return f"{out}\ndocs:   {a}\nedem:   {b}"
    return out
