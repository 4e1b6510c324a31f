"""``python -m liquidrotor``: the ``liquidrotor`` command without its console script."""

from .cli import main

main()
