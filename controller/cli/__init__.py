"""The ``braille-sim`` command: one module per subcommand (``dot``, ``dot3d``, ``power``, ``surface``,
``design``, ``margins``, ``translate``, ``type``, ``cache``, ``serve``), each with
``register(subparsers)`` and ``run(args)``. A subcommand parses its arguments, calls one library
function and prints; its heavy imports happen in ``run``, so building the parser (``--help``,
``translate``) stays fast.
Bad input ends in one line, no traceback."""
import argparse
import difflib
import importlib
import os
import sys

# The FE's tangents are thin bands (LAPACK on 1-10 k unknowns): BLAS threads only add their
# start-up, and on a busy 2-core machine they spin against the other work. `dot` on the default
# design: 6.6 s one-threaded, 7.3 s with OpenBLAS's 2 threads on an idle machine, 141 s with the
# other core busy (issue 15). Set before numpy loads; a user's own setting wins.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

SUBCOMMANDS = ("dot", "dot3d", "power", "surface", "design", "margins", "translate", "type", "cache", "serve")


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors ('did you mean' for unknown options: ``main``)."""

    def error(self, message):
        self.exit(2, f"braille-sim: error: {message}\n")


def _subcommand_parser(parser, name):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices.get(name, parser)
    return parser


def _unknown_options(parser, args, extras):
    """The one-line error for options the subcommand does not have, with the closest of its
    own as a hint (never one that only another subcommand has)."""
    sub = _subcommand_parser(parser, args.command)
    known = [s for a in sub._actions for s in a.option_strings]
    hints = [difflib.get_close_matches(b.split("=")[0], known, n=1) for b in extras
             if b.startswith("-")]
    hint = "".join(f" (did you mean {h[0]}?)" for h in hints if h)
    sub.error(f"unrecognized arguments: {' '.join(extras)}{hint}")


def _version():
    from importlib import metadata
    try:
        return metadata.version("braille-sim")
    except metadata.PackageNotFoundError:
        return "unknown (not installed)"


def build_parser():
    parser = Parser(prog="braille-sim", description="Simulator of a refreshable braille display "
                    "made of bistable hard-magnetic elastomer shells.")
    parser.add_argument("--version", action="version", version=f"braille-sim {_version()}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for name in SUBCOMMANDS:
        importlib.import_module(f"controller.cli.{name}").register(sub)
    return parser


def main(argv=None):
    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv:                               # the bare command: what it can do
        parser.print_help()
        return 2
    args, extras = parser.parse_known_args(argv)
    if extras:
        _unknown_options(parser, args, extras)
    from dotfe.units import ConfigError
    try:
        return args.run(args)
    except BrokenPipeError:          # `braille-sim ... | head`: the reader left; no complaint
        import os
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except (ConfigError, ValueError, OSError, RuntimeError) as err:  # incl. ContinuationFailure
        print(f"braille-sim: error: {err}", file=sys.stderr)
        return 2
    except MemoryError:
        print("braille-sim: error: out of memory (the problem asked for is too large for this "
              "machine)", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        # files are written atomically or after the work: nothing half-written is left
        print("braille-sim: interrupted", file=sys.stderr)
        return 130
