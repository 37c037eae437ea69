"""The model: what a structure is, independent of how it is solved (thesis chapters 3 and 4).

``structure``: modules, water, connections, loads and the in-line structure; ``states``: the
joint modes and the types the formulations, the load path and the results share; ``results``:
a solve's results as plain dataclasses with arrays.
"""
from pontoon.model.states import FREE, LOCKED, SPRING, Event, Increment, JointState
from pontoon.model.structure import (Connection, Hydrostatics, Kind, Loads, Module, Structure,
                                     Water)

__all__ = ["FREE", "LOCKED", "SPRING", "Connection", "Event", "Hydrostatics", "Increment",
           "JointState", "Kind", "Loads", "Module", "Structure", "Water"]
