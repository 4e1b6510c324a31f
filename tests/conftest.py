"""Test configuration: deterministic property tests.

Hypothesis draws the same examples on every run (``derandomize``), so CI does not fail on an edge
case found by chance; explore further with ``pytest --hypothesis-profile=explore``.
"""

from hypothesis import settings

settings.register_profile("default", derandomize=True, deadline=None)
settings.register_profile("explore", derandomize=False, deadline=None, max_examples=2000)
settings.load_profile("default")
