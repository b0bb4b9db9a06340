"""Exports of plans and runs: the one view of a plan (view.py) and the route files made from it."""
