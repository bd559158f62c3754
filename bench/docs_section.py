"""Writing a generated section into a hand-written docs page (bench/fidelity.py,
bench/triggers.py): only the text between the generator's two markers is
replaced, so the prose around it stays; the file is replaced atomically."""
import os
import sys


def write_section(path, begin, end, text, whole_file_if_unmarked=False):
    """path None: print text. A page without the markers is refused (or, with
    whole_file_if_unmarked, becomes the markers and the text alone)."""
    if path is None:
        sys.stdout.write(text)
        return
    body = begin + "\n" + text + end + "\n"
    if os.path.exists(path):
        with open(path) as f:
            old = f.read()
        if begin in old and end in old:
            body = old[:old.index(begin)] + begin + "\n" + text + old[old.index(end):]
        elif not whole_file_if_unmarked:
            sys.exit(f"{path} has no markers {begin} … {end}: add them where the section goes")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(body)
    os.replace(tmp, path)
