"""The live view of `braille-sim serve`, for a person at a terminal, and the reader's keys.

``LiveView`` redraws a block of lines in place with plain ANSI escapes (cursor up, erase to end
of line; no curses, no alternate screen), so it works over ssh and in tmux and leaves the last
state on the screen: the line as Unicode braille, every dot up (●) or down (·), the phase of
the refresh in progress (suction, erase, pressure, set, settle) with its device time and energy,
what BRLTTY shows as text, and the session's counts.

``KeyReader`` reads the keyboard (a terminal only) and sends BRLTTY commands: arrows pan
(FWINLT/FWINRT) and move by line (LNUP/LNDN), ``r`` then a cell number and Enter routes, ``q``
quits.
"""
import os
import select
import shutil
import sys
import threading

from coils.config import DOTS_PER_CELL
from controller.braille import to_unicode
from controller.display import dots_to_cells

CELLS_PER_ROW = 20                          # cells per band of the dot picture (60 columns)
KEYS = {b"\x1b[C": "FWINRT", b"\x1b[D": "FWINLT", b"\x1b[A": "LNUP", b"\x1b[B": "LNDN",
        b"\x1b[H": "TOP", b"\x1b[F": "BOT"}
HELP = "keys: <- -> pan, up/down line, r N Enter route to cell N, q quit"


def dot_rows(on, cells_per_row=CELLS_PER_ROW):
    """The dots as text, 3 rows per band of cells: '●' up, '·' down, cells apart by a space."""
    cells = [on[k:k + DOTS_PER_CELL] for k in range(0, len(on), DOTS_PER_CELL)]
    rows = []
    for start in range(0, len(cells), cells_per_row):
        band = cells[start:start + cells_per_row]
        for left, right in ((0, 3), (1, 4), (2, 5)):
            rows.append(" ".join(("●" if c[left] else "·") + ("●" if c[right] else "·")
                                 for c in band))
    return rows


class LiveView:
    """The view; ``update(**state)`` from any thread redraws it. State keys: status (of the
    connection), note (the last message), visual, on (dot states), phase, phase_ms (start, end), refresh_ms, energy_mJ, refresh (the
    refresh's log entry); ``stats`` is a callable giving the server's summary."""

    def __init__(self, n_dots, out=None, stats=None):
        self.out = out or sys.stdout
        self.stats = stats
        self.state = {"status": "starting", "note": "", "visual": "", "on": [False] * n_dots,
                      "phase": "idle", "refresh": None}
        self._lock = threading.Lock()
        self._drawn = 0

    def update(self, **state):
        with self._lock:
            self.state.update(state)
            self._draw()

    def message(self, text):
        """A one-line message (an error, a warning, news of the connection)."""
        self.update(note=text)

    def _phase_line(self):
        s, entry = self.state, self.state["refresh"]
        if s["phase"] not in ("idle", "shown"):
            begin, end = s.get("phase_ms", (0.0, 0.0))
            return (f"refreshing: {s['phase']:<8} {begin:7.1f} - {end:7.1f} ms of "
                    f"{s.get('refresh_ms', 0.0):.1f} ms, energy {s.get('energy_mJ', 0.0):.1f} mJ")
        if entry is None:
            return "no refresh yet"
        verdict = "verified" if entry["verified"] else "NOT VERIFIED"
        return (f"refresh {entry['n']}: {entry['refresh_ms']:.1f} ms, {entry['dots_changed']} "
                f"dots changed, {entry['energy_mJ']:.1f} mJ, peak {entry['peak_current_A']:.1f} "
                f"A, {verdict}; latency {entry['latency_ms']:.0f} ms")

    def _stats_line(self):
        if self.stats is None:
            return ""
        s = self.stats()
        return (f"session: {s['refreshes']} refreshes of {s['received']} lines "
                f"({s['superseded']} superseded), dots 7-8 not shown: {s['dots_7_8_dropped']}, "
                f"errors {s['errors']}, energy {s['energy_mJ'] / 1e3:.2f} J")

    def lines(self):
        s = self.state
        return ([f"BRLTTY: {s['status']}", "line:   " + to_unicode(dots_to_cells(s["on"]))]
                + ["  " + row for row in dot_rows(s["on"])]
                + [self._phase_line(), f"text:   {s['visual'].rstrip()}", self._stats_line(),
                   f"note:   {s['note']}", HELP])

    def _draw(self):
        width = max(20, shutil.get_terminal_size().columns - 1)    # a wrapped line breaks it
        lines = [line[:width] for line in self.lines()]
        up = f"\x1b[{self._drawn}A\r" if self._drawn else ""
        self.out.write(up + "".join(line + "\x1b[K\n" for line in lines))
        self.out.flush()
        self._drawn = len(lines)


class KeyReader:
    """Keys from a terminal on ``fd`` to ``send(command)``; ``quit()`` on 'q'. Does nothing
    where ``fd`` is not a terminal."""

    def __init__(self, send, quit, fd=None):
        self.send, self.quit = send, quit
        self.fd = sys.stdin.fileno() if fd is None else fd
        self._saved, self._stop, self._thread = None, threading.Event(), None
        self._route = None                 # digits typed after 'r', or None

    def start(self):
        if not os.isatty(self.fd):
            return self
        import termios
        import tty
        self._saved = termios.tcgetattr(self.fd)
        tty.setcbreak(self.fd)
        self._thread = threading.Thread(target=self._loop, daemon=True, name="keys")
        self._thread.start()
        return self

    def stop(self):
        self._stop.set()
        if self._thread is not None:
            self._thread.join(1.0)
        if self._saved is not None:
            import termios
            termios.tcsetattr(self.fd, termios.TCSADRAIN, self._saved)

    def _loop(self):
        while not self._stop.is_set():
            ready, _, _ = select.select([self.fd], [], [], 0.2)
            if ready:
                self.key(os.read(self.fd, 16))

    def key(self, data):
        """One read from the keyboard: an escape sequence, or keys typed."""
        if data in KEYS:
            self.send(KEYS[data])
            return
        for ch in data.decode("ascii", "replace"):
            self._char(ch)

    def _char(self, ch):
        if self._route is not None:            # after 'r': digits, then Enter
            if ch.isdigit():
                self._route += ch
                return
            if ch in "\r\n" and self._route:
                self.send(f"Route {int(self._route)}")
            self._route = None
        elif ch == "r":
            self._route = ""
        elif ch == "q":
            self.quit()
