"""The ``liquidrotor`` application: the typer app, ``--version`` and ``--verbose``."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Annotated

import typer
from typer.core import TyperGroup

from .common import EXIT_INPUT, say

# click's exception classes as typer uses them (typer >= 0.20 vendors its own click): the
# bases of typer.BadParameter are UsageError and ClickException in every version.
UsageError = typer.BadParameter.__mro__[1]
ClickException = typer.BadParameter.__mro__[2]


class OneLineError(UsageError):
    """A usage error shown as the package's one line ``error: ...`` on stderr (exit code 2)."""

    def show(self, file=None) -> None:
        """Print ``error: message`` (one line) on stderr."""
        typer.echo(f"error: {self.format_message()}", err=True)


def _one_line(exc) -> OneLineError:
    text = " ".join(exc.format_message().split())
    if isinstance(exc, UsageError) and exc.ctx is not None:
        text += f" (see {exc.ctx.command_path} --help)"
    new = OneLineError(text)
    new.exit_code = exc.exit_code if isinstance(exc, UsageError) else EXIT_INPUT
    return new


@contextmanager
def _usage_errors() -> Iterator[None]:
    try:
        yield
    except OneLineError:
        raise
    except ClickException as exc:  # typer's and click's own: the same one-line style
        raise _one_line(exc) from None


class App(TyperGroup):
    """The command group: click's and typer's usage errors printed as ``error: ...`` lines."""

    def make_context(self, *args, **kwargs):
        """Parse the group's own arguments; a usage error becomes one ``error:`` line."""
        with _usage_errors():
            return super().make_context(*args, **kwargs)

    def invoke(self, ctx):
        """Run the command; its usage errors (bad option values) become one ``error:`` line."""
        with _usage_errors():
            return super().invoke(ctx)


app = typer.Typer(
    cls=App,
    help="Dynamics of liquid-filled rotors in hydrodynamic journal bearings.",
    no_args_is_help=True,
    add_completion=False,
    rich_markup_mode=None,  # help texts are text: "[dimensional]" keeps its brackets
    pretty_exceptions_enable=False,
)

#: Loggers that stay quiet unless --verbose (a sweep prints its own progress).
QUIET = ("distributed", "dask", "bokeh", "tornado", "asyncio")


def set_verbosity(verbose: bool) -> None:
    """liquidrotor's log at INFO and Dask's messages shown with ``verbose``, else warnings only."""
    logging.getLogger("liquidrotor").setLevel(logging.INFO if verbose else logging.WARNING)
    for name in QUIET:
        logging.getLogger(name).setLevel(logging.INFO if verbose else logging.CRITICAL)


def _version(flag: bool) -> None:
    if flag:
        from .. import __version__

        say(f"liquidrotor {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: Annotated[bool, typer.Option(
        "--version", callback=_version, is_eager=True, help="Print the version and exit.")] = False,
    verbose: Annotated[bool, typer.Option(
        "--verbose", help="Log details, and Dask's messages, on stderr.")] = False,
) -> None:  # fmt: skip
    """Dynamics of liquid-filled rotors in hydrodynamic journal bearings."""
    set_verbosity(verbose)
