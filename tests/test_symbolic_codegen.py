"""``python -m symbolic.codegen`` (symbolic.codegen.main): writes what ``generate()`` returns to
its target, says so on stdout, and exits 0.  (That the checked-in symbolic/element_code.py is
generate()'s output: tests/test_symbolic_elements.py.)  Run here on a target in a temporary
folder, with a stand-in text for generate() (the real one takes seconds of sympy)."""
from __future__ import annotations

from symbolic import codegen


def test_main_writes_the_generated_module_to_its_target_and_says_so(tmp_path, monkeypatch, capsys):
    target = tmp_path / "element_code.py"
    monkeypatch.setattr(codegen, "TARGET", target)
    monkeypatch.setattr(codegen, "generate", lambda: "# generated\n")
    assert codegen.main([]) == 0
    assert target.read_text() == "# generated\n"
    assert capsys.readouterr().out == f"wrote {target}\n"
