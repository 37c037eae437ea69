"""The input header of ``pontoon solve --report`` (pontoon.io.report.header: PONTOON's PONT.OUT
words, numbers as GW-BASIC prints them, a leading blank for a non-negative value and no 0 before
the point), line by line for two hand-made chains: one of unequal modules (EI per module, one of
them none; K = rho g b per module; lengths listed), an elastic and a hinged-rigid joint and
three kinds of load; one of equal modules (CONSTANT ... ALL), a symmetric half, a hinged and a
rigid joint and joint moments.  The values are exact in binary (g = 10, breadths 1/2, 1/4,
1/8), so each line is typed from the data by hand.  Before these, only the legacy program's
recordings held such lines; the clean report's header was read by no test."""
from __future__ import annotations

from types import SimpleNamespace

from pontoon.io.report import FORMAT_NOTE, header, report
from pontoon.model import Connection, Loads, Module, Structure, Water

WATER = Water(1000.0, 10.0)


def test_a_chain_of_unequal_modules_lists_each_module_s_ei_k_and_length():
    mods = [Module(0.5, 0.5, 0.2, 0.03, EI=40.0), Module(0.75, 0.25, 0.2, 0.03, EI=55.0),
            Module(1.5, 0.125, 0.3, 0.05)]
    loads = Loads(3, joint_forces=[0, 4.0, 0, 0], centre_forces=[10.0, 0, -6.0], uniform=[0, 20.0, 0])
    st = Structure(mods, [Connection.elastic(12.5), Connection.hinged_rigid(0.01, 0.02)], loads, WATER)
    assert header(st) == [
        "IN THE NAME OF GOD", "ANALYSIS OF THE FLOATING STRUCTUR", "ANTISYMMETRIC STRUCTURE",
        FORMAT_NOTE, "NUMBER OF JOINTS: 4", "NUMBER OF MEMBERS: 3",
        "MEMBER PROPERTIES:", "EI(1)= 40", "EI(2)= 55", "EI(3)= none",
        "SPRING COEFICENT:", "K(1)= 5000", "K(2)= 2500", "K(3)= 1250",
        "CONNECTIONS:", "JOINT 2: elastic k= 12.5", "JOINT 3: hinged-rigid +.01 -.02",
        "MEMBERS LENGTH:  .5  .75  1.5",
        "LOADING CASES:", "MEMBERS LOADS:", "P(2)= 20", "MEMBER CENTRE LOADS:", "FC(1)= 10",
        "FC(3)=-6", "JOINT LOADS:", "F(2)= 4"]


def test_a_half_of_equal_modules_states_each_property_once():
    m = Module(0.5, 0.25, 0.2, 0.03, EI=200.0)
    loads = Loads(3, joint_moments=[0, 3.0, -1.5, 0], centre_forces=[0, 8.0, 0])
    st = Structure([m] * 3, [Connection.hinged(), Connection.rigid()], loads, WATER, 0.0, True)
    assert header(st) == [
        "IN THE NAME OF GOD", "ANALYSIS OF THE FLOATING STRUCTUR", "SYMMETRIC STRUCTURE",
        FORMAT_NOTE, "NUMBER OF JOINTS: 4", "NUMBER OF MEMBERS: 3",
        "MEMBER PROPERTIES:", "CONSTANT EI 200 ALL", "SPRING COEFICENT:", "CONSTANT K 2500 ALL",
        "CONNECTIONS:", "JOINT 2: hinged", "JOINT 3: rigid", "CONSTANT MEMBERS LENGTH: .5 ALL",
        "LOADING CASES:", "MEMBER CENTRE LOADS:", "FC(2)= 8", "JOINT MOMENTS:", "M(2)= 3",
        "M(3)=-1.5"]
    assert FORMAT_NOTE.startswith("(PONTOON'S PONT.OUT FORMAT AND WORDS: ")


def test_the_report_names_the_formulation_and_lists_the_events_before_the_cycles():
    m = Module(0.5, 0.25, 0.2, 0.03, EI=200.0)
    st = Structure([m] * 2, [Connection.hinged_rigid(0.01)], Loads(2), WATER)
    events = [SimpleNamespace(load_factor=0.25, joint=1, change="locks +"),
              SimpleNamespace(load_factor=0.12345678912345, joint=1, change="unlocks")]
    result = SimpleNamespace(formulation="beams", coefficients="derived", events=events, steps=[])
    lines = report(st, result).splitlines()
    assert lines[len(header(st)):] == ["FORMULATION: beams  COEFFICIENTS: derived", "EVENTS:",
                                       "R= .25 JOINT 2 locks +", "R= .1234567891 JOINT 2 unlocks"]


def test_a_middle_module_unlike_its_ends_is_listed_too():
    """EI, K and length equal at both ends, different in the middle: each is listed per module."""
    ends = Module(0.5, 0.5, 0.2, 0.03, EI=40.0)
    st = Structure([ends, Module(0.75, 0.25, 0.2, 0.03, EI=55.0), ends],
                   [Connection.hinged()] * 2, Loads(3), WATER)
    lines = header(st)
    i = lines.index("MEMBER PROPERTIES:")
    assert lines[i:] == ["MEMBER PROPERTIES:", "EI(1)= 40", "EI(2)= 55", "EI(3)= 40",
                         "SPRING COEFICENT:", "K(1)= 5000", "K(2)= 2500", "K(3)= 5000",
                         "CONNECTIONS:", "JOINT 2: hinged", "JOINT 3: hinged",
                         "MEMBERS LENGTH:  .5  .75  .5", "LOADING CASES:"]
