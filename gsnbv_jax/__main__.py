"""The ``gsnbv`` command and ``python -m gsnbv_jax``.

``--version`` is answered here, before the CLI is imported: ``gsnbv_jax.cli`` loads JAX
and MuJoCo (seconds) for every other command. Everything else goes to ``cli.main``.
"""

from __future__ import annotations

import importlib
import sys
from importlib.metadata import version


def asks_version(args: list[str]) -> bool:
    """``--version`` among the options before the command (typer's eager root option)."""
    for arg in args:
        if arg == "--version":
            return True
        if not arg.startswith("-"):  # the command: its options are its own
            return False
    return False


def main(argv: list[str] | None = None) -> None:
    args = sys.argv[1:] if argv is None else list(argv)
    if asks_version(args):
        print(f"gsnbv_jax {version('gsnbv_jax')}")
        return
    importlib.import_module("gsnbv_jax.cli").main(argv)


if __name__ == "__main__":
    main()
