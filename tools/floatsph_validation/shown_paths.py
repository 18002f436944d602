"""Paths as the validation reports print them: never absolute, so that a
report reads the same whichever machine and folder produced it."""
import os
import re

from .runner import SOURCE_DIR


def _inside(path, folder):
    return os.path.commonpath([path, folder]) == folder


def shown_path(path, report_dir):
    """`path` relative to the repository root when it lies inside it, else
    relative to `report_dir` (the folder of the file that prints it) when it
    lies there, else its file name alone."""
    p = os.path.abspath(path)
    for base in (SOURCE_DIR, os.path.abspath(report_dir)):
        if _inside(p, base):
            return os.path.relpath(p, base)
    return os.path.basename(p)


def without_absolute_paths(text, report_dir):
    """`text` with the repository root and `report_dir` (and anything under
    them) written relative, as shown_path writes them."""
    bases = sorted({SOURCE_DIR, os.path.abspath(report_dir)}, key=len, reverse=True)
    for base in bases:
        shown = shown_path(base, report_dir)
        text = text.replace(base + os.sep, "" if shown == "." else shown + os.sep)
        text = re.sub(re.escape(base) + r"(?![\w.-])", shown, text)
    return text
