"""Argument types and small helpers shared by the subcommands.

Every number on the command line is checked where it is parsed: a non-finite value ('nan',
'inf') never reaches the work. Every output path is checked before the work starts
(``output_dir``, ``output_file``), so a result is never computed and then lost to a path that
cannot be written.
"""
import argparse
import math
import os
import sys
from pathlib import Path


def positive_float(name):
    """An argparse type: a number > 0, else a one-line error naming the option ``name``."""
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not (value > 0 and math.isfinite(value)):
            raise argparse.ArgumentTypeError(f"{name} must be positive and finite, got {text}")
        return value
    return parse


def number(text):
    """An argparse type: any finite number."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def output_dir(option, directory):
    """``directory`` (for ``option``) made if missing and checked writable, before any work;
    a one-line ValueError naming it otherwise."""
    out = Path(directory)
    if out.exists() and not out.is_dir():
        raise ValueError(f"{option} {out}: exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise ValueError(f"{option} {out}: cannot make the directory ({err.strerror})") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise ValueError(f"{option} {out}: the directory is not writable")
    return out


def output_file(option, path):
    """``path`` (for ``option``) checked writable before any work: its directory exists and
    may be written, and it is not a directory; a one-line ValueError naming it otherwise."""
    out = Path(path)
    if out.is_dir():
        raise ValueError(f"{option} {out}: is a directory, not a file name")
    parent = out.parent if str(out.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"{option} {out}: no such directory {parent}")
    if not os.access(parent, os.W_OK | os.X_OK) or (out.exists() and not os.access(out, os.W_OK)):
        raise ValueError(f"{option} {out}: not writable")
    return out


def add_config(parser, help="device configuration (YAML); default: shipped"):
    """The --config FILE option."""
    parser.add_argument("--config", metavar="FILE", help=help)


def add_no_cache(parser):
    """The --no-cache option of the commands that build a device."""
    parser.add_argument("--no-cache", action="store_true", dest="no_cache",
                        help="build the device afresh and store nothing (default: reuse the "
                             "device build cache, `braille-sim cache info`)")


def say(text):
    """A progress callback: ``  ... text`` on standard error."""
    print(f"  ... {text}", file=sys.stderr, flush=True)
