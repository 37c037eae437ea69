"""symbolic.pontoon_code's reading of the listing's statements, on statements made up for the
purpose where the listing itself never takes a branch: the storage map of its docstring
(``K(J1 + a, c)`` is the local entry (a, a - 4 + c); ``F(J1 + a)`` dof a; T1, M1, T2, M2 the end
terms 0-3), a statement that is not an increment refused by line, and the split of a line into
its assignments (IF/FOR/REM/NEXT parts left out, targets written one way)."""
from __future__ import annotations

import pytest

from symbolic import pontoon_code as PC
from symbolic.pontoon_code import Statement


@pytest.mark.parametrize("target, index", [
    ("K(J1, 4)", (0, 0)), ("K(J1 + 1, 3)", (1, 0)), ("K(J1 + 3, 1)", (3, 0)),
    ("K(J1 + 2, 4)", (2, 2)), ("K(J1 + 3, 2)", (3, 1)),
    ("KB(1, 1)", (0, 0)), ("KB(2, 3)", (1, 2)), ("KB(4, 1)", (3, 0)),
    ("F(J1)", 0), ("F(J1 + 1)", 1), ("F(J1 + 3)", 3),
    ("T1(I)", 0), ("M1(I)", 1), ("T2(I)", 2), ("M2(I)", 3),
    ("J1", None), ("Y(I)", None)])
def test_each_target_is_the_local_entry_the_storage_map_says(target, index):
    assert Statement(1, target, "0").local_index() == index


def test_an_increment_is_the_right_hand_side_after_its_target():
    st = Statement(329, "K(J1 + 2, 4)", "K(J1 + 2, 4) + 3 * EI(I) / L ^ 3")
    assert st.increment_text == "+3*EI(I)/L^3"


def test_a_statement_that_is_not_an_increment_is_refused_by_its_line():
    st = Statement(329, "K(J1 + 2, 4)", "3 * EI(I) / L ^ 3 + K(J1 + 2, 4)")
    with pytest.raises(ValueError, match=r"^PONTOON:329: K\(J1 \+ 2, 4\) = 3 \* EI\(I\) / L \^ 3 "
                                         r"\+ K\(J1 \+ 2, 4\) is not an increment$"):
        st.increment_text


def test_a_line_splits_into_its_assignments_with_their_targets_written_one_way(monkeypatch):
    monkeypatch.setitem(PC.TEXT, 9999, "J1 = 2 * SS - 3: IF J(I) = 0 THEN GOSUB 234: "
                                       "K( J1+1 ,3 ) = K(J1 + 1, 3) + 2: REM X = 1: "
                                       "FOR I = 1 TO N: NEXT I: ' Y = 2: F(J1+ 1) = F(J1 + 1) + P(I)")
    got = PC.statements(9999)
    assert got == [Statement(9999, "J1", "2 * SS - 3"),
                   Statement(9999, "K(J1 + 1, 3)", "K(J1 + 1, 3) + 2"),
                   Statement(9999, "F(J1 + 1)", "F(J1 + 1) + P(I)")]
