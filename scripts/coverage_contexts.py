"""A coverage.py plugin for scripts/coverage_map.py: label what each pytest test executes with
the test's node id, in the pytest process and in the Python processes the test starts.

* In the pytest process a context starts at ``_pytest.runner.runtestprotocol(item, ...)``, the
  frame that runs one test's setup, call and teardown: the label is ``item.nodeid``, so that a
  fixture's work counts for the test that first needed it.
* In a process a test started (``pontoon`` on the command line; coverage's ``patch =
  subprocess``), the label is the node id pytest put in ``PYTEST_CURRENT_TEST`` while the test
  ran (children inherit the environment).

coverage.py calls ``dynamic_context`` for a new frame while no context is open and closes the
context when the frame that opened it returns (coverage.py's "Measurement contexts").
"""
from __future__ import annotations

import os

import coverage


class TestContexts(coverage.CoveragePlugin):
    def __init__(self) -> None:
        # pytest sets PYTEST_CURRENT_TEST only while a test runs: a process that starts with it
        # set was started by a test
        self.child = "PYTEST_CURRENT_TEST" in os.environ

    def dynamic_context(self, frame):                          # noqa: ANN001 - coverage's API
        if self.child:
            current = os.environ.get("PYTEST_CURRENT_TEST", "")
            return current.rsplit(" (", 1)[0] if current else None
        if frame.f_code.co_name == "runtestprotocol":
            item = frame.f_locals.get("item")
            return getattr(item, "nodeid", None)
        return None


def coverage_init(reg, options) -> None:                       # noqa: ANN001 - coverage's API
    reg.add_dynamic_context(TestContexts())
