"""Bad input on the command line: one line, a non-zero exit, no traceback, and no work started.

Every numeric option of every subcommand (found by walking the parser, so a new option is
covered the day it lands) is given non-finite values; every integer option a negative one; the
output paths are checked before the work (the work itself is replaced by a function that fails
the test if it is reached); Ctrl-C ends in one line and exit 130.
"""
import argparse
import signal

import pytest

from controller import cli


def _commands(parser, path=()):
    """(subcommand path, its parser) for every leaf subcommand."""
    subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    if not subs:
        yield path, parser
        return
    for name, sub in subs[0].choices.items():
        yield from _commands(sub, path + (name,))


def _positionals(parser):
    return ["x" for a in parser._actions if not a.option_strings and a.nargs is None
            and not isinstance(a, argparse._SubParsersAction)]


def _takes(action, text):
    try:
        action.type(text)
        return True
    except (argparse.ArgumentTypeError, TypeError, ValueError):
        return False


def _options(kind):
    """(argv prefix, option) for every option whose type parses a float (kind "float") or
    only integers (kind "int"), over every subcommand."""
    out = []
    for path, parser in _commands(cli.build_parser()):
        for a in parser._actions:
            if not a.option_strings or a.type is None or a.choices is not None:
                continue
            is_float = _takes(a, "1.5")
            if (kind == "float" and is_float) or (kind == "int" and not is_float
                                                  and _takes(a, "3")):
                out.append((list(path) + _positionals(parser), a.option_strings[0]))
    return out


class _Alarm(Exception):
    pass


def _run(argv, capsys):
    """(exit code, stderr) of ``braille-sim argv``, failing if it runs for 20 s (work began)."""
    def ring(signum, frame):
        raise _Alarm(f"{argv} still running after 20 s: the bad value reached the work")
    old = signal.signal(signal.SIGALRM, ring)
    signal.alarm(20)
    try:
        code = cli.main(argv)
    except SystemExit as stop:
        code = stop.code
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    return code, capsys.readouterr().err


def _one_line_error(code, err, expected=2):
    assert code == expected, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("braille-sim: "), err
    assert "Traceback" not in err


def test_the_walk_finds_the_numeric_options():
    found = {opt for _, opt in _options("float")}
    assert {"--thickness-mm", "--pressure-kPa", "--write-pressure-kPa", "--critical-field-mT",
            "--power-loss-ms", "--min-height-mm"} <= found
    assert {"--sweep", "--modes", "--lines", "--workers", "--points"} <= {
        opt for _, opt in _options("int")}


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
def test_every_numeric_option_refuses_a_non_finite_value(value, capsys):
    for prefix, option in _options("float"):
        _one_line_error(*_run(prefix + [f"{option}={value}"], capsys))


def test_every_integer_option_refuses_a_negative_value(capsys):
    for prefix, option in _options("int"):
        _one_line_error(*_run(prefix + [option, "-1"], capsys))


def test_an_absurd_design_is_refused_before_the_solver(monkeypatch, capsys):
    import dotfe
    monkeypatch.setattr(dotfe, "characterize", _reached)
    _one_line_error(*_run(["dot", "--diameter-mm", "1e9"], capsys))


def _reached(*args, **kwargs):
    raise AssertionError("the work started before the output path was checked")


@pytest.mark.parametrize("argv, target", [
    (["dot", "--save", "{missing}/x.json"], ("dotfe", "characterize")),
    (["dot", "--plot", "{file}"], ("dotfe", "characterize")),
    (["margins", "--plot", "{file}"], ("controller.margins", "device_line_margins")),
    (["power", "--pulse-library", "{file}"], ("controller.power", "device_power_budget")),
    (["type", "abc", "--plot", "{file}"], ("controller.report_type", "type_text")),
    (["design", "--plot", "{file}"], ("cell.design_space", "design_space")),
])
def test_an_unwritable_output_is_found_before_the_work(argv, target, tmp_path, monkeypatch,
                                                        capsys):
    import importlib
    monkeypatch.setattr(importlib.import_module(target[0]), target[1], _reached)
    a_file = tmp_path / "a_file"
    a_file.write_text("")
    argv = [a.format(missing=tmp_path / "missing", file=a_file) for a in argv]
    code, err = _run(argv, capsys)
    _one_line_error(code, err)
    assert str(tmp_path) in err                      # the path is named


def test_ctrl_c_ends_in_one_line_and_exit_130(monkeypatch, capsys):
    import controller.report_type

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt
    monkeypatch.setattr(controller.report_type, "type_text", interrupted)
    code, err = _run(["type", "abc"], capsys)
    _one_line_error(code, err, expected=130)
    assert "interrupted" in err


def test_an_unknown_option_is_hinted_only_with_the_subcommands_own(capsys):
    """`dot --foo` once suggested `--out`, an option of another subcommand."""
    code, err = _run(["dot", "--foo"], capsys)
    _one_line_error(code, err)
    dot_options = {s for p in [_commands(cli.build_parser())] for path, sub in p
                   if path == ("dot",) for a in sub._actions for s in a.option_strings}
    hinted = err.split("did you mean ")[1].rstrip("?)\n") if "did you mean" in err else None
    assert hinted is None or hinted in dot_options
    code, err = _run(["type", "abc", "--lins", "2"], capsys)
    _one_line_error(code, err)
    assert "did you mean --lines?" in err


def test_version_and_the_bare_command(capsys):
    from importlib import metadata
    with pytest.raises(SystemExit) as stop:
        cli.main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out.strip() == f"braille-sim {metadata.version('braille-sim')}"
    assert cli.main([]) == 2
    out = capsys.readouterr().out
    assert out.startswith("usage: braille-sim") and all(c in out for c in cli.SUBCOMMANDS)
