"""The tie rule of pontoon.io.summary.largest: of mirror-image joints whose values differ only by
round-off, the first is named, whichever path (fast or full) left the last digit larger.  The
reproduction's moving-load table names its clean-sweep joint this way (unit 8's joints 8 and 9
deflect equally: the fast path had w8 - w9 = +2.5e-14 m, the full path -2.1e-15 m)."""
import numpy as np

from pontoon.io.summary import largest


def test_round_off_does_not_decide_which_of_two_equal_joints_is_named():
    w = np.array([0.0, 0.0123, 0.0123 * (1 + 2e-13), 0.005])
    assert int(np.argmax(w)) == 2                    # what argmax alone would name
    assert largest(w, absolute=False) == [1, 2]
    assert largest(w[::-1].copy(), absolute=False) == [1, 2]


def test_signed_and_absolute_largest():
    w = np.array([0.2, -0.3, 0.1])
    assert largest(w) == [1]                         # |w|: the downward one
    assert largest(w, absolute=False) == [0]         # signed: the largest value
    assert largest(np.array([-0.5, -0.2]), absolute=False) == [1]
    assert largest(np.zeros(3)) == [0, 1, 2]
