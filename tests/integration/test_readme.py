"""Every Python example in README.md runs, as a doctest, with the outputs it shows."""

from __future__ import annotations

import doctest
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"


def _blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


def test_every_python_block_is_a_doctest():
    blocks = _blocks()
    assert blocks, "README.md has no python example"
    for b in blocks:
        assert b.lstrip().startswith(">>> "), f"not a doctest, so never run:\n{b[:200]}"


def test_readme_examples_run():
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    globs: dict = {}
    attempted = 0
    for k, block in enumerate(_blocks()):
        test = parser.get_doctest(block, globs, f"README.md block {k + 1}", str(README), 0)
        result = runner.run(test, clear_globs=False)
        assert result.failed == 0, f"README.md block {k + 1}: {result.failed} example(s) failed"
        globs = test.globs   # later blocks continue where the earlier ones left off
        attempted += result.attempted
    assert attempted >= 20
