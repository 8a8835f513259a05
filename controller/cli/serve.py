"""`braille-sim serve`: the simulated display, driven by the real BRLTTY through its Virtual
('vr') braille driver (``controller.serve``), with a live view in the terminal."""
import signal
import sys
import threading

from controller.cli.common import add_config, add_no_cache, output_file, positive_float, say

DEFAULT_API_OFFSET = 10        # --brltty: BrlAPI at 127.0.0.1:10 (TCP port 4111)
RECORDED = 50                  # --record: the last refreshes plotted (each ~1e4 samples)


def register(sub):
    p = sub.add_parser("serve", help="the simulated display on BRLTTY's vr driver: every line "
                       "BRLTTY sends refreshed by the firmware model, verified and logged")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--connect", metavar="ADDRESS", help="connect to BRLTTY started with "
                       "-b vr -d server:ADDRESS (a Unix socket /path, or [host]:port)")
    where.add_argument("--listen", metavar="ADDRESS", help="listen at ADDRESS for BRLTTY "
                       "started with -b vr -d client:ADDRESS")
    where.add_argument("--brltty", action="store_true", help="start BRLTTY here (its files in "
                       "a private directory, stopped on exit) and connect to it")
    p.add_argument("--brlapi", type=int, default=DEFAULT_API_OFFSET, metavar="N",
                   help="with --brltty: BrlAPI at 127.0.0.1:N, TCP port 4101+N (default "
                   f"{DEFAULT_API_OFFSET})")
    p.add_argument("--text-table", metavar="NAME", help="with --brltty: BRLTTY's text table "
                   "(-t); 'brf' is 6-dot, the default en-nabcc uses dots 7-8")
    p.add_argument("--model", choices=("slots", "stepped"), default="slots",
                   help="slots: per-dot dynamic thresholds (default, fast); stepped: every "
                   "pulse time-stepped")
    p.add_argument("--no-pace", action="store_false", dest="pace",
                   help="run refreshes as fast as they compute (default: device time paced "
                   "to the wall clock)")
    p.add_argument("--log", metavar="FILE", help="the refresh log, JSON lines ('-': stdout)")
    p.add_argument("--no-view", action="store_false", dest="view",
                   help="no live view (default: shown when standard output is a terminal)")
    p.add_argument("--record", metavar="FILE", help="write the timeline of the session's last "
                   f"{RECORDED} refreshes as PNG on exit (uses the stepped model)")
    p.add_argument("--keys", metavar="LIST", help="scripted keys sent once connected, comma-"
                   "separated BRLTTY commands: 'FWINRT,Route 3'")
    p.add_argument("--duration", type=positive_float("--duration"), metavar="S",
                   help="stop after S seconds (default: run until Ctrl-C or 'q')")
    add_config(p)
    add_no_cache(p)
    p.add_argument("--surface", metavar="FILE", help="response surface (default: the shipped one)")
    p.set_defaults(run=run)
    return p


def _check(args):
    """Every option checked before the device is built."""
    from controller import vr_protocol
    from controller.serve import socket_address
    for address in (args.connect, args.listen):
        if address:
            socket_address(address)
    keys = [k.strip() for k in (args.keys or "").split(",") if k.strip()]
    for key in keys:
        vr_protocol.command_line(key)
    if args.record:
        output_file("--record", args.record)
    if args.log and args.log != "-":
        output_file("--log", args.log)
    if not 0 <= args.brlapi <= 60000:
        raise ValueError(f"--brlapi must be 0 to 60000, got {args.brlapi}")
    return keys


def _scripted(server, keys, stop):
    """Send the scripted keys once the display is connected, 0.2 s apart."""
    while not server.connected and not stop.wait(0.05):
        pass
    for key in keys:
        if stop.wait(0.2):
            return
        server.send(key)


def _summary_line(s):
    verdict = "every one verified" if not s["not_verified"] else \
        f"{s['not_verified']} NOT verified"
    per_hour = s["energy_per_hour_J"] or 0.0
    return (f"serve: {s['refreshes']} refreshes for {s['received']} lines from BRLTTY "
            f"({s['superseded']} superseded, {s['unchanged']} unchanged), {verdict}; dots 7-8 "
            f"not shown: {s['dots_7_8_dropped']}; errors: {s['errors']}; device time "
            f"{s['device_time_ms']:.1f} ms, energy {s['energy_mJ'] / 1e3:.3f} J in "
            f"{s['session_s']:.1f} s ({per_hour:.1f} J per hour)")


def _start_brltty(args):
    from controller.brltty import SIX_DOT_PREFERENCES, Brltty
    brltty = Brltty(api_offset=args.brlapi, text_table=args.text_table,
                    preferences=SIX_DOT_PREFERENCES).start()
    say(f"BRLTTY started (vr driver at {brltty.socket_path}); BrlAPI clients: host "
        f"127.0.0.1:{args.brlapi} (TCP port {brltty.api_port}), e.g. python -m "
        f"controller.brltty --host 127.0.0.1:{args.brlapi} 'Hello, world!'")
    return brltty


def run(args):
    from controller.live_view import KeyReader, LiveView
    from controller.report_type import build_display
    from controller.serve import DisplayServer
    keys = _check(args)
    display = build_display(args.config, args.surface, say, not args.no_cache)
    brltty = _start_brltty(args) if args.brltty else None
    address = brltty.socket_path if brltty else (args.connect or args.listen or
                                                 "127.0.0.1:35752")
    show = args.view and sys.stdout.isatty()
    view = LiveView(len(display.on)) if show else None
    log = (sys.stdout if args.log == "-" else open(args.log, "w")) if args.log else None
    server = DisplayServer(display, address, listen=bool(args.listen),
                           model="stepped" if args.record else args.model, pace=args.pace,
                           log=log, say=view.message if view else say, view=view,
                           keep_results=RECORDED if args.record else 0)
    stop = threading.Event()
    handlers = {n: signal.signal(n, lambda *_: stop.set()) for n in (signal.SIGINT,
                                                                      signal.SIGTERM)}
    reader = KeyReader(server.send, stop.set) if view else None
    try:
        if view:
            view.stats = server.summary
            reader.start()
        server.start()
        threading.Thread(target=_scripted, args=(server, keys, stop), daemon=True).start()
        stop.wait(args.duration)
    finally:
        if reader:
            reader.stop()
        if brltty:
            server.closing()
            brltty.stop()          # first: BRLTTY ends at once while the display is connected
        server.stop()
        if log not in (None, sys.stdout):
            log.close()
        for signum, handler in handlers.items():
            signal.signal(signum, handler)
    return _finish(args, server, display)


def _finish(args, server, display):
    if args.record and server.results:
        from controller.timeline_plot import plot_timeline
        plot_timeline(list(server.results), display, args.record)
        say(f"timeline of {len(server.results)} refreshes written to {args.record}")
    s = server.summary()
    print(_summary_line(s), file=sys.stderr if args.log == "-" else sys.stdout)
    return 0 if not s["not_verified"] else 1
