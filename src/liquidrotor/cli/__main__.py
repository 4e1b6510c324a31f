"""``python -m liquidrotor.cli``: the ``liquidrotor`` command without its console script."""

from . import main

main()
