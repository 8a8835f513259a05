"""The simulated display driven by the real BRLTTY (its Virtual 'vr' driver) and written to by a
real BrlAPI client (Debian's python3-brlapi). Every test starts its own BRLTTY in a private
directory under /tmp (short: Unix socket paths stay under 108 bytes), on a free BrlAPI port,
and the fixture stops it and removes its socket, whatever the test did to it.

The bad-input test alone talks to a stand-in for the driver (a socket of its own): the real
BRLTTY never sends malformed lines.
"""
import io
import json
import socket
import time

import pytest

from controller import brltty as brl
from controller import louis
from controller.braille import cell
from controller.display import Display, dots_to_cells
from controller.live_view import KeyReader, LiveView, dot_rows
from controller.serve import DisplayServer
from controller.vr_protocol import parse_dots, six_dot

needs_brltty = pytest.mark.needs_library("brltty", brl.missing_reason())
needs_louis = pytest.mark.needs_library("liblouis", louis.missing_reason())
TIMEOUT = 5.0          # s: anything BRLTTY does here takes well under a second


def wait_until(predicate, timeout=TIMEOUT, what="the condition"):
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.01)


class Rig:
    """A BRLTTY, the displays attached to it and its BrlAPI clients, all cleaned up."""

    def __init__(self, new_display, mode="server"):
        self.new_display, self.brltty = new_display, brl.Brltty(mode=mode)
        self.servers, self.clients, self.messages = [], [], []

    def serve(self, **options):
        options.setdefault("listen", self.brltty.mode == "client")
        server = DisplayServer(self.new_display(), self.brltty.socket_path,
                               say=self.messages.append, **options).start()
        self.servers.append(server)
        return server

    def client(self):
        connection = brl.connect_client(self.brltty.api_address)
        self.clients.append(connection)
        return connection

    def close(self):
        for connection in self.clients:
            try:
                connection.closeConnection()
            except Exception:           # already gone with its BRLTTY
                pass
        self.brltty.stop(grace=0.5)    # first: while a display is connected SIGTERM works
        for server in self.servers:
            server.stop()


@pytest.fixture(scope="module")
def new_display():
    """Fresh displays (all dots OFF) of the shipped device, built once through the device
    build cache (the tests' own, tests/conftest.py) and warmed up (numba compiled)."""
    built = Display.build()
    Display(built.config, built.line, built.slot_model).show_cells([cell(1)], model="slots")
    return lambda: Display(built.config, built.line, built.slot_model)


@pytest.fixture
def rig(new_display):
    made = []

    def make(mode="server"):
        made.append(Rig(new_display, mode))
        return made[-1]

    yield make
    for r in made:
        r.close()
        assert not r.brltty.alive
        assert not brl.os.path.exists(r.brltty.socket_path)


def started(rig, **options):
    """BRLTTY in server mode with a display connected and past BRLTTY's start message."""
    r = rig()
    r.brltty.start()
    server = r.serve(**options)
    wait_until(lambda: server.counts["refreshes"] >= 1, what="BRLTTY's first lines")
    return r, server


def shows(server, cells):
    n = server.display.cells_per_line
    return lambda: dots_to_cells(server.display.on) == list(cells) + [0] * (n - len(cells))


def last_refresh(server):
    return [e for e in server.events if e["event"] == "refresh"][-1]


@needs_brltty
def test_hello_world_is_shown_with_the_six_dot_rule(rig):
    r, server = started(rig)
    client = r.client()
    written = server.now()
    client.writeText("Hello, world!")
    # en-nabcc, BRLTTY's default text table: the capital H is 1257, dot 7 marking the capital
    sent = parse_dots("1257|15|123|123|135|6||2456|135|1235|123|145|2346")
    expected, dropped = six_dot(sent)
    assert dropped == [(1, 7)]
    wait_until(shows(server, expected), what="Hello, world! on the line")
    assert server.wait_idle()
    entry = last_refresh(server)
    assert entry["verified"] and entry["dots_7_8_dropped"] == 1
    assert server.counts["dropped"] >= 1 and server.counts["not_verified"] == 0
    assert any("dots 7-8" in m for m in r.messages)          # said, not silently dropped
    print(f"writeText to dots verified: {entry['finished_at_ms'] - written * 1e3:.1f} ms "
          f"(device refresh {entry['refresh_ms']} ms)")


@needs_brltty
@needs_louis
def test_grade_2_unicode_braille_passes_through(rig):
    r, server = started(rig)
    cells, _, unknown = louis.translate_line(louis.find_table("en-ueb-g2.ctb"),
                                             "the knowledge of braille")
    assert not unknown and len(cells) < 20            # contracted: fewer cells than letters
    r.client().writeText("".join(chr(0x2800 + c) for c in cells))
    wait_until(shows(server, cells), what="the grade 2 cells")
    assert server.wait_idle() and last_refresh(server)["dots_7_8_dropped"] == 0


@needs_brltty
def test_twenty_writes_in_100_ms_coalesce(rig):
    r, server = started(rig)
    client = r.client()
    assert server.wait_idle()
    before = dict(server.counts)
    for k in range(20):
        client.writeText(f"line {chr(ord('a') + k)}")          # line a ... line t
        time.sleep(0.005)
    last = [cell(1, 2, 3), cell(2, 4), cell(1, 3, 4, 5), cell(1, 5), 0, cell(2, 3, 4, 5)]
    wait_until(shows(server, last), what="the last write shown")
    assert server.wait_idle()
    delta = {k: server.counts[k] - before.get(k, 0) for k in
             ("received", "refreshes", "superseded", "unchanged", "failed")}
    print(f"20 writes in 100 ms: {delta}")
    assert delta["refreshes"] < 20 and delta["superseded"] >= 1
    assert delta["received"] == (delta["refreshes"] + delta["superseded"] + delta["unchanged"]
                                 + delta["failed"])
    assert last_refresh(server)["verified"]


@needs_brltty
def test_pan_and_route_keys_reach_the_client(rig):
    r, server = started(rig, pace=False)
    brlapi = brl.import_brlapi()
    client = r.client()
    assert server.send("FWINRT")
    assert client.readKeyWithTimeout(1000) == brlapi.KEY_TYPE_CMD | brlapi.KEY_CMD_FWINRT
    assert server.send("Route 3")
    assert client.readKeyWithTimeout(1000) == brlapi.KEY_TYPE_CMD | (brlapi.KEY_CMD_ROUTE + 3)


@needs_brltty
def test_reconnect_shows_the_current_content_again(rig):
    r, server = started(rig, pace=False)
    client = r.client()
    client.writeText("abc")
    abc = [cell(1), cell(1, 2), cell(1, 4)]
    wait_until(shows(server, abc), what="abc")
    received = server.counts["received"]
    server.drop_connection()
    wait_until(lambda: server.counts["connections"] == 2 and server.counts["received"] >
               received, what="the driver restarted and sending again")
    client.writeText("xyz")
    wait_until(shows(server, [cell(1, 3, 4, 6), cell(1, 3, 4, 5, 6), cell(1, 3, 5, 6)]),
               what="xyz after the reconnection")
    assert any(e["event"] == "disconnected" for e in server.events)


@needs_brltty
def test_brltty_killed_is_reported_and_the_dots_stay(rig):
    r, server = started(rig, pace=False)
    r.client().writeText("abc")
    wait_until(shows(server, [cell(1), cell(1, 2), cell(1, 4)]), what="abc")
    assert server.wait_idle()
    on = server.display.on.copy()
    r.brltty.kill()
    wait_until(lambda: any(e["event"] == "waiting" for e in server.events),
               what="the display reporting BRLTTY gone")
    assert any(e["event"] == "disconnected" for e in server.events)
    assert (server.display.on == on).all() and not server.connected
    assert all(t.is_alive() for t in server._threads)


@needs_brltty
def test_brltty_as_the_client_of_a_listening_display(rig):
    r = rig(mode="client")
    server = r.serve(pace=False)          # listening before BRLTTY starts: it connects at once
    r.brltty.start()
    wait_until(lambda: server.connected, what="BRLTTY connecting")
    # past BRLTTY's start message before a client writes, as ``started`` waits in server mode
    # (writing at once lost the text once in CI: the client came before the driver was up)
    wait_until(lambda: server.counts["refreshes"] >= 1, what="BRLTTY's first lines")
    r.client().writeText("abc")
    wait_until(shows(server, [cell(1), cell(1, 2), cell(1, 4)]), what="abc")


def test_bad_input_is_one_line_each_and_the_display_goes_on(new_display, tmp_path_factory):
    path = str(tmp_path_factory.mktemp("vr") / "d.sock")
    with socket.socket(socket.AF_UNIX) as listener:
        listener.bind(path)
        listener.listen(1)
        messages = []
        server = DisplayServer(new_display(), path, pace=False, say=messages.append).start()
        driver = None
        try:
            driver, _ = listener.accept()
            driver.settimeout(TIMEOUT)
            assert driver.recv(100) == b"cells 40\n"
            bad = [b"Frobnicate 3", b'Braille "12|x"', b'Braille "1|2', b"\x00\xff\xfe garbage",
                   b'Braille "' + b"|" * 40 + b'1"']
            driver.sendall(b'Braille "1|12"\n' + b"\n".join(bad) + b'\nBraille "123|1"\n')
            wait_until(lambda: server.counts["errors"] == len(bad), what="five errors")
            assert server.wait_idle()
            assert shows(server, [cell(1, 2, 3), cell(1)])()
            errors = [e["message"] for e in server.events if e["event"] == "error"]
            assert all("\n" not in m and m.startswith("bad input") for m in errors)
            assert "41 cells" in errors[-1] and "1 raised" in errors[-1]
            assert server.send("LNDN") and driver.recv(100) == b"LNDN\n"
        finally:
            server.stop()
            if driver is not None:
                driver.close()


@needs_brltty
def test_serve_command_starts_brltty_logs_and_stops_clean(new_display, tmp_path):
    from controller.cli import main
    log = tmp_path / "serve.jsonl"
    offset = brl.free_api_offset(40)
    code = main(["serve", "--brltty", "--brlapi", str(offset), "--duration", "2.5", "--no-view",
                 "--log", str(log), "--keys", "FWINRT"])
    events = [json.loads(line) for line in log.read_text().splitlines()]
    kinds = [e["event"] for e in events]
    assert code == 0 and kinds[0] == "connected" and kinds[-1] == "summary"
    assert "refresh" in kinds and {"event": "key", "command": "FWINRT"}.items() <= \
        [e for e in events if e["event"] == "key"][0].items()
    assert all(e["verified"] for e in events if e["event"] == "refresh")
    assert "error" not in kinds and "disconnected" not in kinds
    with socket.socket() as probe:                        # BRLTTY gone: its BrlAPI port free
        probe.bind(("127.0.0.1", brl.BRLAPI_BASE_PORT + offset))


def test_live_view_redraws_in_place_within_the_terminal(new_display):
    out = io.StringIO()
    display = new_display()
    view = LiveView(len(display.on), out=out)
    view.update(status="connected", visual="Hello")
    first = out.getvalue()
    view.update(on=[True] * len(display.on), phase="set", phase_ms=(35.0, 38.2),
                refresh_ms=40.1, energy_mJ=270.0)
    redraw = out.getvalue()[len(first):]
    n = first.count("\n")
    assert redraw.startswith(f"\x1b[{n}A\r") and redraw.count("\n") == n
    assert "⠿" * 40 in redraw and "set" in redraw and "40.1 ms" in redraw
    assert dot_rows([True, False, False, True, True, False])[:3] == ["●●", "·●", "··"]


def test_reader_keys_become_brltty_commands():
    sent, quit = [], []
    keys = KeyReader(sent.append, lambda: quit.append(1), fd=-1)
    for data in (b"\x1b[C", b"\x1b[D", b"\x1b[B", b"r12\r", b"r", b"3", b"\n", b"rx", b"q"):
        keys.key(data)
    assert sent == ["FWINRT", "FWINLT", "LNDN", "Route 12", "Route 3"] and quit == [1]
