"""The documents' Python examples run: the "From Python" page's in order in
one namespace (a block followed by a ``text`` block prints exactly that),
the README's, and the README's one-line check."""

from __future__ import annotations

import contextlib
import io
import re
import subprocess
import sys

from conftest import ROOT

PAGE = ROOT / "docs" / "python.md"
README = ROOT / "README.md"


def blocks(text):
    """(language, code) of every fenced block, in order."""
    return [(m.group(1), m.group(2)) for m in re.finditer(r"^```(\w*)\n(.*?)^```$", text, re.S | re.M)]


def run_blocks(path):
    """Runs every python block of a document; the namespace, and how many
    printed what the text block after them shows."""
    found = blocks(path.read_text())
    namespace = {"__name__": "__main__"}
    checked = 0
    for i, (lang, code) in enumerate(found):
        if lang != "python":
            continue
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(code, f"{path}:block {i}", "exec"), namespace)
        if i + 1 < len(found) and found[i + 1][0] == "text":
            assert out.getvalue() == found[i + 1][1], f"{path.name} block {i} printed:\n{out.getvalue()}"
            checked += 1
    return namespace, checked


def test_the_from_python_page_runs():
    assert sum(1 for lang, _ in blocks(PAGE.read_text()) if lang == "python") >= 6
    namespace, checked = run_blocks(PAGE)
    assert checked >= 1
    # The design search found the optimum inside its bounds, at the barrel's mass.
    best = namespace["best"]
    assert best.success and 0.2 < best.x < 0.21
    assert abs(namespace["mass_kg"](namespace["design"](best.x)) - namespace["barrel_mass_kg"]) < 1e-9
    assert namespace["disturbance_mrad"](best.x) < namespace["disturbance_mrad"](0.2)


def test_the_readmes_python_runs():
    namespace, _ = run_blocks(README)
    assert len(namespace["study"]) == 32
    # The README's install check: its `python -c` line prints the paper's frequencies.
    (line,) = [l for l in README.read_text().splitlines() if l.startswith('python -c "import stepbeam')]
    code = line[len('python -c "') : -1]
    printed = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert printed.startswith("[  28.52922778  119.07060921  276.73617975  479.32662402"), printed
