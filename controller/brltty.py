"""Running the real BRLTTY with its Virtual ('vr') braille driver, and its BrlAPI client.

``Brltty`` starts a foreground BRLTTY that needs no console, speech or configuration (all its
files in one private directory), waits until its driver socket and its BrlAPI server are up,
and stops it cleaning up after it: SIGTERM, then SIGKILL (in server mode BRLTTY ignores SIGTERM
until a display has connected), then the socket file a killed BRLTTY leaves behind (the next
start would fail on it). BrlAPI listens on TCP port 4101 + N for ``-A host=127.0.0.1:N``.

``import_brlapi`` loads Debian's ``python3-brlapi`` bindings into our virtual environment.
"""
import os
import shutil
import signal
import socket
import stat
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BRLAPI_BASE_PORT = 4101                    # BrlAPI's TCP port for host=...:0
SYSTEM_DIST_PACKAGES = "/usr/lib/python3/dist-packages"
INSTALL_HINT = ("install Debian's brltty and python3-brlapi (apt-get install brltty "
                "python3-brlapi; tools/sysdeps.sh does it where it may)")
UNIX_PATH_MAX = 107                        # sun_path holds 108 bytes with its NUL
# BRLTTY preferences (-F FILE) that suit a 6-dot display: 6-dot computer braille, and a cursor
# in dots 1-6 (all six, blinking so the character under it shows) instead of dots 7-8.
SIX_DOT_PREFERENCES = ("braille-variant computer6\nscreen-cursor-style block\n"
                       "blinking-screen-cursor yes\n")


def check_socket_path(path):
    """``path``, or ValueError when it is too long for a Unix socket."""
    if len(os.fsencode(path)) > UNIX_PATH_MAX:
        raise ValueError(f"{path}: a Unix socket path must stay under 108 bytes; choose a "
                         "shorter one")
    return path


def import_brlapi():
    """The ``brlapi`` module. Debian builds it for the system Python (3.11, as our venv's) into
    the system dist-packages, which a venv does not see: that directory is put on sys.path
    for this one import and taken off again, so nothing else is loaded from it."""
    try:
        import brlapi
        return brlapi
    except ImportError:
        pass
    sys.path.append(SYSTEM_DIST_PACKAGES)
    try:
        import brlapi
    except ImportError as err:
        raise RuntimeError(f"the BrlAPI Python bindings cannot be loaded ({err}): "
                           f"{INSTALL_HINT}") from None
    finally:
        sys.path.remove(SYSTEM_DIST_PACKAGES)
    return brlapi


def missing_reason():
    """None when BRLTTY and the BrlAPI bindings are there, else why not (for the tests)."""
    if shutil.which("brltty") is None and not os.path.exists("/usr/sbin/brltty"):
        return f"brltty is not installed: {INSTALL_HINT}"
    try:
        import_brlapi()
    except RuntimeError as err:
        return str(err)
    return None


def brltty_executable():
    return shutil.which("brltty") or "/usr/sbin/brltty"


def free_api_offset(first=10):
    """An N >= first whose BrlAPI port 4101 + N is free on 127.0.0.1 now."""
    for n in range(first, first + 500):
        with socket.socket() as probe:
            try:
                probe.bind(("127.0.0.1", BRLAPI_BASE_PORT + n))
            except OSError:
                continue
            return n
    raise RuntimeError("no free TCP port for BrlAPI near "
                       f"{BRLAPI_BASE_PORT + first}")


class Brltty:
    """A BRLTTY process on the vr driver. ``mode`` "server": it listens on ``socket_path`` and
    the display connects; "client": the display listens there and BRLTTY connects."""

    def __init__(self, directory=None, mode="server", api_offset=None, text_table=None,
                 preferences=None, log_level="info"):
        if mode not in ("server", "client"):
            raise ValueError(f"BRLTTY's vr driver mode is 'server' or 'client', not {mode!r}")
        self._own_dir = directory is None
        self.dir = Path(directory or tempfile.mkdtemp(prefix="brl", dir="/tmp"))
        self.socket_path = check_socket_path(str(self.dir / "vr.sock"))
        self.mode, self.text_table, self.log_level = mode, text_table, log_level
        self.api_offset = free_api_offset() if api_offset is None else api_offset
        self.preferences = preferences
        self.process = None

    @property
    def api_address(self):
        """The BrlAPI host for clients, as brlapi.Connection wants it (bytes)."""
        return f"127.0.0.1:{self.api_offset}".encode()

    @property
    def api_port(self):
        return BRLAPI_BASE_PORT + self.api_offset

    def command(self):
        d = str(self.dir)
        cmd = [brltty_executable(), "-n", "-e", "-f", "/dev/null", "-F", f"{d}/prefs",
               "-U", d, "-W", d, "-P", f"{d}/brltty.pid", "-b", "vr",
               "-d", f"{self.mode}:{self.socket_path}", "-x", "no", "-s", "no",
               "-A", f"auth=none,host=127.0.0.1:{self.api_offset}", "-M", "1",
               "-l", self.log_level]
        return cmd + (["-t", self.text_table] if self.text_table else [])

    def start(self, timeout=5.0):
        """Start BRLTTY; in server mode wait until its driver socket exists."""
        self.dir.mkdir(parents=True, exist_ok=True)
        if self.mode == "server":          # a killed BRLTTY's socket file would stop it
            self._remove_socket()
        (self.dir / "prefs").write_text(self.preferences or "")
        log = open(self.dir / "brltty.log", "w")
        self.process = subprocess.Popen(self.command(), stdin=subprocess.DEVNULL, stdout=log,
                                        stderr=subprocess.STDOUT, cwd=self.dir)
        log.close()
        if self.mode == "server":
            deadline = time.monotonic() + timeout
            while not os.path.exists(self.socket_path):
                if self.process.poll() is not None or time.monotonic() > deadline:
                    tail = self.log_tail()
                    self.stop()
                    raise RuntimeError(f"BRLTTY did not start its vr driver: {tail}")
                time.sleep(0.01)
        return self

    def log_tail(self, lines=3):
        try:
            text = (self.dir / "brltty.log").read_text(errors="replace").splitlines()
        except OSError:
            return "(no log)"
        return " | ".join(text[-lines:])

    @property
    def alive(self):
        return self.process is not None and self.process.poll() is None

    def kill(self):
        """SIGKILL, as a crash: the socket file stays behind (``stop`` removes it)."""
        if self.alive:
            self.process.send_signal(signal.SIGKILL)
            self.process.wait()

    def stop(self, grace=1.0):
        """Stop BRLTTY (SIGTERM, then SIGKILL after ``grace`` s) and remove its socket; the
        private directory too when it was made here."""
        if self.alive:
            self.process.terminate()
            try:
                self.process.wait(grace)
            except subprocess.TimeoutExpired:
                self.kill()
        if self.mode == "server":          # in client mode the socket is the display's
            self._remove_socket()
        if self._own_dir:
            shutil.rmtree(self.dir, ignore_errors=True)

    def _remove_socket(self):
        remove_socket_file(self.socket_path)

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()


def remove_socket_file(path):
    """Remove the socket file at ``path`` if there is one (left behind by a killed process);
    ValueError when something that is not a socket is there (never removed)."""
    try:
        if not stat.S_ISSOCK(os.stat(path).st_mode):
            raise ValueError(f"{path} exists and is not a socket")
        os.unlink(path)
    except FileNotFoundError:
        pass


def connect_client(address, timeout=5.0):
    """A BrlAPI ``Connection`` to ``address`` (b"127.0.0.1:N") in tty mode, retried until
    BrlAPI answers or ``timeout`` s have passed."""
    brlapi = import_brlapi()
    deadline = time.monotonic() + timeout
    while True:
        try:
            connection = brlapi.Connection(address, b"none")
            break
        except (brlapi.ConnectionError, OSError) as err:
            if time.monotonic() > deadline:
                raise RuntimeError(f"BrlAPI at {address.decode()} does not answer: "
                                   f"{err}") from None
            time.sleep(0.05)
    connection.enterTtyModeWithPath([])
    return connection


def main(argv=None):
    """``python -m controller.brltty [--host 127.0.0.1:N] [--seconds S] TEXT``: a BrlAPI client
    writes TEXT (Unicode braille passes through) and holds it S s, or until Ctrl-C (BRLTTY
    shows the screen again when its client goes)."""
    import argparse
    parser = argparse.ArgumentParser(prog="python -m controller.brltty",
                                     description=main.__doc__.split(":", 1)[1].strip())
    parser.add_argument("text")
    parser.add_argument("--host", default="127.0.0.1:10", help="BrlAPI host (default "
                        "127.0.0.1:10, TCP port 4111: what `braille-sim serve --brltty` starts)")
    parser.add_argument("--seconds", type=float, default=60.0)
    args = parser.parse_args(argv)
    try:
        connection = connect_client(args.host.encode())
        connection.writeText(args.text)
        print(f"written to BrlAPI at {args.host}; holding it {args.seconds:g} s (Ctrl-C ends)")
        time.sleep(args.seconds)
    except (RuntimeError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
