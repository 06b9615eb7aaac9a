"""The documentation runs: README.md's Python session is a doctest, and every
```python block of docs/python.md runs from the repository root (the first
one is also run against the installed package by install_consumer)."""
import doctest
import re

import pytest

from conftest import ROOT


def test_the_readme_session(monkeypatch):
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"^```pycon\n(.*?)^```$", readme, flags=re.M | re.S)
    assert len(blocks) == 1, "README.md should have one ```pycon session"
    monkeypatch.chdir(ROOT)  # its paths are relative to the repository root
    test = doctest.DocTestParser().get_doctest(blocks[0], {}, "README.md", "README.md", 0)
    assert len(test.examples) >= 6
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test)
    assert runner.failures == 0, f"{runner.failures} README example(s) print something else (see above)"


DOC_BLOCKS = re.findall(r"^```python\n(.*?)^```$", (ROOT / "docs" / "python.md").read_text(encoding="utf-8"),
                        flags=re.M | re.S)


def test_docs_python_has_its_sections():
    assert len(DOC_BLOCKS) >= 5


@pytest.mark.parametrize("index", range(len(DOC_BLOCKS)))
def test_docs_python_block_runs(index, monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    try:
        exec(compile(DOC_BLOCKS[index], f"docs/python.md block {index}", "exec"), {"__name__": "__main__"})
    except SystemExit as e:
        assert e.code in (0, None), f"block {index} exited {e.code}"
    out = capsys.readouterr().out
    if index == 0:
        assert re.search(r"^VERIFIED", out, flags=re.M)
