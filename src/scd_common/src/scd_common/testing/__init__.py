"""Test scaffolding shared by the workspace's packages' tests, so each has one home.

Only tests import these modules: ``fuzz`` needs hypothesis and ``roscore`` needs rosgraph and a
``roscore`` executable; the rest of scd_common stays free of both.
"""
