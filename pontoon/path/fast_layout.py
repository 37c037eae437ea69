"""The fast load path's state layout: the fields of its static tables ``T`` and mutable state ``S``.

pontoon.path.fast.Engine builds ``T`` and ``S`` as tuples of arrays with these fields;
pontoon.path.fast_state (the update rules) and pontoon.path.fast_kernel (the event loop) read
them.  Plain integers, no numba: pontoon.path.fast reads them without loading the kernels.
"""
from __future__ import annotations

# fields of the static tables T (a table: (ptr, other, value, cond), see pontoon.path.kernels;
# *_C: (ptr, rows) by column, *_S: (ptr, rows) by slot)
(T_A, T_B, T_PHI, T_MU, T_OUT, T_PHI_C, T_MU_C, T_OUT_C, T_PHI_S, T_MU_S, T_OUT_S, T_HR, T_STOPS,
 T_ZOB, T_MODE0, T_TLO, T_THI, T_PAR, T_TOL, T_ALL) = range(20)
# T_PAR: kl, ku, edge (unknowns), minimum margin, p (unknowns per block, 0: no blocks)
KL, KU, EDGE, MIN_MARGIN, P = range(5)
# fields of the mutable state S
(S_XU, S_SF, S_SI, S_OUTL, S_OSTAMP, S_BUF, S_TREES, S_F, S_I, S_G, S_W, S_SL, S_SR, S_BW,
 S_LS) = range(15)
# rows of S_XU (per unknown): the increment, X's base and lambda0, the right-hand side of the
# current modes, work (the twisted solve), the change of a window
X, XB, XL, RHS, Y, D = range(6)
# rows of S_SF (per slot): phi and mu (base, lambda0, rate) and the next event's load factor
PB, PL, PR, MB, ML, MR, CAND = range(7)
# rows of S_SI (per slot): load-path state, solver mode, held, marginal, stamps
STATES, MODE, HELD, MARG, STAMP_PHI, STAMP_MU, STAMP_SLOT = range(7)
# rows of S_BUF: touched rows of phi, mu, out; affected slots; critical slots; marginal list
BUF_PHI, BUF_MU, BUF_OUT, AFFECTED, CRIT, MLIST = range(6)
# rows of S_TREES: next event (min), largest |phi rate|, largest |mu rate| (max)
TC, TP, TM = range(3)
# indices into the float (F) and integer (I) scalars of the state
LAM, SP, SM, SPREF, SMREF = 0, 1, 2, 3, 4
(EVENTS, SOLVES, ZERO, MARGIN, TICK, NMARG, HASH, BUDGET, NHELD, SINCE, WINDOWS, WIDTH,
 TRIES, BLOCKS, TWISTED, NMLIST, NSEEN) = range(17)
FINISH, COMPLEX, LIMIT, SINGULAR, CYCLE = 0, 1, 2, 3, 4
