"""`braille-sim serve`: the simulated display as a display that the real BRLTTY drives through
its Virtual ('vr') braille driver.

``DisplayServer`` connects to BRLTTY's driver (``-d server:SOCKET``; ``listen=True`` waits for
BRLTTY's ``-d client:SOCKET`` instead), announces the line's cells and runs the firmware model
on every line BRLTTY sends. Two threads: the connection reads and parses lines (bad input is a
one-line error and the display carries on); the refresher runs one refresh at a time. While a
refresh is in progress the newest requested content wins (coalescing): an older request still
waiting is superseded, and counted. A refresh changes only the dots that differ (the firmware
plans from what it believes the line shows). Device time is paced to the wall clock (a refresh
of 40 ms takes 40 ms) unless ``pace=False``. Every request is accounted for:
``received == refreshes + superseded + unchanged + failed`` (unchanged: the same 6 dots as
already shown; failed: a refresh the model could not run, reported).

Each event is one JSON line in the log (``event``: connected, disconnected, waiting, refresh,
key, error, warning, summary; ``t_ms``: ms since the server started); a refresh's line has
requested_at_ms, started_at_ms, finished_at_ms, latency_ms, refresh_ms (device time),
dots_changed, dots_7_8_dropped, energy_mJ, peak_current_A and verified.
"""
import collections
import json
import socket
import threading
import time
from dataclasses import dataclass

from controller import vr_protocol
from controller.braille import to_unicode
from controller.brltty import check_socket_path, remove_socket_file

DEFAULT_TCP_PORT = 35752                 # the vr driver's default port
RETRY_S = 0.2                            # between connection attempts
KEPT_EVENTS = 10000                      # events kept in memory (the log file has them all)


@dataclass
class Request:
    cells: list              # 6-dot cells, padded to the line
    requested_at: float      # s since the server started
    dropped: int             # dots 7-8 BRLTTY sent that the line cannot show


def socket_address(address):
    """(family, address) of "/path/to/socket" (Unix) or "[host]:port" (TCP)."""
    if address.startswith("/") or address.startswith("."):
        return socket.AF_UNIX, check_socket_path(address)
    host, _, port = address.rpartition(":") if ":" in address else (address, "", "")
    try:
        return socket.AF_INET, (host or "127.0.0.1", int(port) if port else DEFAULT_TCP_PORT)
    except ValueError:
        raise ValueError(f"{address!r}: not a socket path (/...) or [host]:port") from None


class DisplayServer:
    """The display on BRLTTY's vr driver. ``say``: where one-line messages go; ``log``: a text
    file for the JSON lines; ``view``: a ``controller.live_view.LiveView`` or None;
    ``keep_results``: how many of the last RefreshResults to keep in ``results``."""

    def __init__(self, display, address, listen=False, model="slots", pace=True, log=None,
                 say=None, view=None, keep_results=0):
        if model not in ("slots", "stepped"):
            raise ValueError(f"model must be 'slots' or 'stepped', not {model!r}")
        self.display, self.listen, self.model, self.pace = display, listen, model, pace
        self.family, self.address = socket_address(address)
        self.log, self.view = log, view
        self.say = say or (lambda text: None)
        self.t0 = time.monotonic()
        self.events = collections.deque(maxlen=KEPT_EVENTS)
        self.results = collections.deque(maxlen=keep_results or 0)   # the last RefreshResults
        self.counts = collections.Counter()
        self.energy = 0.0                 # J, every refresh of the session
        self.visual = ""
        self._cond = threading.Condition()
        self._pending, self._busy = None, False
        self._stop, self._closing = threading.Event(), threading.Event()
        self._sock, self._listener = None, None
        self._send_lock, self._log_lock = threading.Lock(), threading.Lock()
        self._threads = []

    # -- life cycle -------------------------------------------------------------------------
    def start(self):
        if self.listen:
            self._listener = self._listen()
        for target in (self._connection_loop, self._refresh_loop):
            thread = threading.Thread(target=target, daemon=True, name=target.__name__)
            thread.start()
            self._threads.append(thread)
        return self

    def closing(self):
        """Say that the end is near: BRLTTY going away now is no news (not reported)."""
        self._closing.set()

    def stop(self):
        """Stop both threads (a refresh in progress finishes first), close the sockets and
        log the session's summary."""
        self._closing.set()
        self._stop.set()
        self.drop_connection()
        with self._cond:
            self._cond.notify_all()
        for thread in self._threads:
            thread.join(10.0)
        if self._listener is not None:
            self._listener.close()
            if self.family == socket.AF_UNIX:
                remove_socket_file(self.address)
        self._event("summary", **self.summary())

    def now(self):
        return time.monotonic() - self.t0

    @property
    def connected(self):
        return self._sock is not None

    def drop_connection(self):
        """Close the connection to BRLTTY (the driver restarts; we connect again)."""
        sock = self._sock
        if sock is not None:
            try:
                sock.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass

    def wait_idle(self, timeout=5.0):
        """Wait until no request is waiting and no refresh runs; False on timeout."""
        with self._cond:
            return self._cond.wait_for(lambda: self._pending is None and not self._busy,
                                       timeout)

    def summary(self):
        wall = self.now()
        return {"received": self.counts["received"], "refreshes": self.counts["refreshes"],
                "superseded": self.counts["superseded"], "unchanged": self.counts["unchanged"],
                "failed": self.counts["failed"],
                "dots_7_8_dropped": self.counts["dropped"], "errors": self.counts["errors"],
                "not_verified": self.counts["not_verified"],
                "device_time_ms": round(self.display.clock * 1e3, 3),
                "energy_mJ": round(self.energy * 1e3, 3), "session_s": round(wall, 3),
                "energy_per_hour_J": round(self.energy / wall * 3600, 3) if wall > 0 else None}

    # -- messages and the log -----------------------------------------------------------------
    def _event(self, kind, **fields):
        entry = {"event": kind, "t_ms": round(self.now() * 1e3, 3), **fields}
        self.events.append(entry)
        if self.log is not None:
            with self._log_lock:
                self.log.write(json.dumps(entry, ensure_ascii=False) + "\n")
                self.log.flush()
        return entry

    def _error(self, message):
        self.counts["errors"] += 1
        self._event("error", message=message)
        self.say(f"error: {message}")

    def _note(self, kind, message):
        """An event said in one line; the connection's news is the view's status too."""
        self._event(kind, message=message)
        self.say(message)
        if kind != "warning":
            self._view(status=kind)

    def _view(self, **state):
        if self.view is not None:
            self.view.update(**state)

    # -- the connection -----------------------------------------------------------------------
    def _listen(self):
        if self.family == socket.AF_UNIX:
            remove_socket_file(self.address)
        listener = socket.socket(self.family, socket.SOCK_STREAM)
        if self.family == socket.AF_INET:
            listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        listener.bind(self.address)
        listener.listen(1)
        listener.settimeout(RETRY_S)
        return listener

    def _open(self):
        """A connected socket, or None after one attempt (or one wait) that did not give one."""
        if self.listen:
            try:
                sock, _ = self._listener.accept()
            except socket.timeout:
                return None
            return sock
        sock = socket.socket(self.family, socket.SOCK_STREAM)
        sock.settimeout(1.0)
        try:
            sock.connect(self.address)
        except OSError:
            sock.close()
            raise
        return sock

    def _connection_loop(self):
        waiting_said = False
        while not self._stop.is_set():
            try:
                sock = self._open()
            except OSError as err:
                if not waiting_said and not self._closing.is_set():
                    self._note("waiting", f"waiting for BRLTTY's vr driver at {self.address} "
                               f"({err.strerror or err}); retrying every {RETRY_S:g} s")
                    waiting_said = True
                self._stop.wait(RETRY_S)
                continue
            if sock is None:
                continue
            waiting_said = False
            reason = self._session(sock)
            if not self._closing.is_set():
                self._note("disconnected", f"BRLTTY's driver disconnected ({reason}); the "
                           "dots stay as they are; connecting again")

    def _session(self, sock):
        """Talk to the driver until the connection ends; the reason it ended."""
        sock.settimeout(RETRY_S)
        buffer = b""
        try:
            with self._send_lock:
                self._sock = sock
                sock.sendall(vr_protocol.cells_line(self.display.cells_per_line))
            self.counts["connections"] += 1
            self._note("connected", f"connected to BRLTTY's vr driver at {self.address} "
                       f"({self.display.cells_per_line} cells)")
            while not self._stop.is_set():
                try:
                    data = sock.recv(65536)
                except socket.timeout:
                    continue
                if not data:
                    return "the connection was closed"
                buffer = self._take_lines(buffer + data)
            return "stopped"
        except OSError as err:
            return f"connection lost: {err.strerror or err}"
        finally:
            with self._send_lock:
                self._sock = None
            sock.close()

    def _take_lines(self, buffer):
        """Handle every complete line of ``buffer``; what is left of it."""
        *lines, rest = buffer.split(b"\n")
        for line in lines:
            try:
                self._handle(line)
            except Exception as err:      # a line we fail on is reported, the display goes on
                self._error(f"could not handle a line from BRLTTY ({type(err).__name__}: "
                            f"{err}): {line[:48]!r}")
        if len(rest) > vr_protocol.MAX_LINE_BYTES:
            self._error(f"bad input from BRLTTY: {len(rest)} bytes without a line feed; "
                        "discarded")
            rest = b""
        return rest

    def _handle(self, line):
        try:
            message = vr_protocol.parse(line)
        except vr_protocol.ProtocolError as err:
            self._error(f"bad input from BRLTTY: {err}: {line[:48]!r}")
            return
        if message.kind == "braille":
            self._request(list(message.cells))
        elif message.kind == "visual":
            self.visual = message.text
            self._view(visual=message.text)
        # "status": this display has no status cells

    def _request(self, cells):
        n = self.display.cells_per_line
        if len(cells) > n:
            raised = sum(bin(c).count("1") for c in cells[n:])
            self._error(f"bad input from BRLTTY: a Braille line of {len(cells)} cells for a "
                        f"line of {n}; cells {n + 1}-{len(cells)} ignored ({raised} raised "
                        "dots among them), as the protocol says")
            cells = cells[:n]
        shown, dropped = vr_protocol.six_dot(cells)
        self.counts["received"] += 1
        if dropped:
            if not self.counts["dropped"]:
                self._note("warning", "BRLTTY sends dots 7-8 (capitals, cursor); this 6-dot "
                           "display shows dots 1-6 and counts the rest (dots_7_8_dropped); "
                           "BRLTTY's -t brf avoids them")
            self.counts["dropped"] += len(dropped)
        with self._cond:
            if self._pending is not None:
                self.counts["superseded"] += 1
            self._pending = Request(shown + [0] * (n - len(shown)), self.now(), len(dropped))
            self._cond.notify_all()

    def send(self, command):
        """Send a BRLTTY command ("FWINRT", "Route 3") as the reader's key; False (and a
        one-line error) when there is no connection."""
        line = vr_protocol.command_line(command)
        with self._send_lock:
            sock = self._sock
            try:
                if sock is None:
                    raise OSError("not connected")
                sock.sendall(line)
            except OSError as err:
                self._error(f"key {command!r} not sent: {err.strerror or err}")
                return False
        self._event("key", command=command)
        return True

    # -- the refreshes ------------------------------------------------------------------------
    def _refresh_loop(self):
        while True:
            with self._cond:
                self._cond.wait_for(lambda: self._pending is not None or self._stop.is_set())
                if self._stop.is_set():
                    return
                request, self._pending, self._busy = self._pending, None, True
            try:
                self._refresh(request)
            except Exception as err:      # a failed refresh is reported, the display goes on
                self.counts["failed"] += 1
                self._error(f"refresh failed: {type(err).__name__}: {err}")
            finally:
                with self._cond:
                    self._busy = False
                    self._cond.notify_all()

    def _shown_cells(self):
        from controller.display import dots_to_cells
        return dots_to_cells(self.display.on)

    def _refresh(self, request):
        if request.cells == self._shown_cells():
            self.counts["unchanged"] += 1
            return
        started = self.now()
        result = self.display.show_cells(request.cells, model=self.model)
        if self.pace or self.view is not None:
            self._play(result, started)
        finished = self.now()
        verified = bool(result.correct and self._shown_cells() == request.cells)
        self.counts["refreshes"] += 1
        self.counts["not_verified"] += not verified
        self.energy += result.energy
        self.results.append(result)
        entry = self._event(
            "refresh", n=self.counts["refreshes"], braille=to_unicode(request.cells),
            requested_at_ms=_ms(request.requested_at), started_at_ms=_ms(started),
            finished_at_ms=_ms(finished), latency_ms=_ms(finished - request.requested_at),
            refresh_ms=_ms(result.refresh_time),
            dots_changed=int((result.initial_on != result.final_on).sum()),
            dots_7_8_dropped=request.dropped, energy_mJ=round(result.energy * 1e3, 3),
            peak_current_A=round(result.peak_current, 3), verified=verified)
        self._view(on=self.display.on.copy(), phase="shown", refresh=entry)
        if not verified:
            self._error(f"refresh {entry['n']} not verified: {len(result.wrong)} dots wrong")

    def _play(self, result, started):
        """Show the refresh's phases as they happen in device time (paced: at the wall clock's
        pace; else at once, for the view)."""
        on = result.initial_on.copy()
        erase = [d for slot in result.plan.erase for d in slot]
        for name, begin, end in result.record.phases:
            if self.pace:
                self._stop.wait(max(0.0, started + begin - self.now()))
            if name == "erase":
                on[erase] = False
            elif name == "set":
                on = result.final_on.copy()
            self._view(phase=name, phase_ms=(_ms(begin), _ms(end)), on=on.copy(),
                       refresh_ms=_ms(result.refresh_time), energy_mJ=result.energy * 1e3)
        if self.pace:
            self._stop.wait(max(0.0, started + result.refresh_time - self.now()))


def _ms(seconds):
    return round(seconds * 1e3, 3)
