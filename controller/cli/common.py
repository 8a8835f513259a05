"""Argument types and small helpers shared by the subcommands."""
import argparse
import sys


def positive_float(name):
    """An argparse type: a number > 0, else a one-line error naming the option ``name``."""
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not value > 0:
            raise argparse.ArgumentTypeError(f"{name} must be positive, got {text}")
        return value
    return parse


def number(text):
    """An argparse type: any number."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None


def add_config(parser, help="device configuration (YAML); default: shipped"):
    """The --config FILE option."""
    parser.add_argument("--config", metavar="FILE", help=help)


def say(text):
    """A progress callback: ``  ... text`` on standard error."""
    print(f"  ... {text}", file=sys.stderr, flush=True)
