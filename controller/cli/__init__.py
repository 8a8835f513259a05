"""The ``braille-sim`` command: one module per subcommand (``dot``, ``power``, ``surface``,
``design``, ``margins``, ``translate``, ``type``, ``cache``), each with ``register(subparsers)`` and
``run(args)``. A subcommand parses its arguments, calls one library function and prints; its
heavy imports happen in ``run``, so building the parser (``--help``, ``translate``) stays fast.
Bad input ends in one line, no traceback."""
import argparse
import difflib
import importlib
import sys

SUBCOMMANDS = ("dot", "power", "surface", "design", "margins", "translate", "type", "cache")


class Parser(argparse.ArgumentParser):
    """argparse with a 'did you mean' for unknown options and one-line errors."""

    def error(self, message):
        if "unrecognized arguments" in message:
            known = [s for p in _all_parsers(self) for a in p._actions for s in a.option_strings]
            bad = message.split(":", 1)[1].split()
            hints = [difflib.get_close_matches(b.split("=")[0], known, n=1) for b in bad]
            hint = "".join(f" (did you mean {h[0]}?)" for h in hints if h)
            message += hint
        self.exit(2, f"braille-sim: error: {message}\n")


def _all_parsers(parser):
    """The parser and its subcommands' parsers (unknown options surface at the top level)."""
    found = [parser]
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                found += _all_parsers(sub)
    return found


def build_parser():
    parser = Parser(prog="braille-sim", description="Simulator of a refreshable braille display "
                    "made of bistable hard-magnetic elastomer shells.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for name in SUBCOMMANDS:
        importlib.import_module(f"controller.cli.{name}").register(sub)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    from dotfe.units import ConfigError
    try:
        return args.run(args)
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
