"""The device build cache: what building a display costs, computed once per device.

Building the shipped display takes about 20 s (the cored coil's magnetostatic FE, 7 s; the dots'
dynamic snap windows, 1,416 integrations of the line, 14 s), and every part of it is a
deterministic function of three things: the device configuration, the response surface and the
code. So it is stored on disk, keyed by a hash of those three:

- the device configuration's values (``section_to_mapping``, the units users write; a comment or
  the key order of the YAML file changes nothing, a value does); the coil model is keyed by
  the coils' section alone, so a new dot design or surface keeps it;
- the surface's checksum (the sha256 its file carries over its payload);
- the package version and a digest of the sources of ``dotfe``, ``coils`` and ``cell``, which
  compute what is stored (an edited model is a new model; ``controller`` only asks).

An entry is one ``.npz`` file per item (``coil_model``: R, L, turns and the line's crosstalk;
``slot_windows``: the dots' dynamic thresholds at every pressure node the firmware asked for;
``margins_lines``: the Monte Carlo lines of ``margins``), plain arrays read with
``allow_pickle=False``. It is written to a temporary file and renamed (atomic), and carries its
key, its item name and a sha256 over its arrays; on reading, an entry whose key, item or digest
does not match, or that cannot be read, is never trusted: it is rebuilt, with a one-line note.

Where: ``$BRAILLE_SIM_CACHE`` if set, else ``$XDG_CACHE_HOME/braille-sim``, else
``~/.cache/braille-sim``; device builds in ``devices/`` there (SPICE transients keep their own
``pulses/`` library, ``coils.drive``). ``braille-sim cache info`` lists it, ``cache clear``
empties it, and ``--no-cache`` on a command builds everything afresh and stores nothing.
"""
import dataclasses
import hashlib
import json
import os
import shutil
import tempfile
from importlib import metadata
from pathlib import Path

import numpy as np

FORMAT = 1                                 # bump when what an item stores changes shape
PACKAGES = ("dotfe", "coils", "cell")      # whose sources compute what is stored
_META = "__meta__"


def cache_root():
    """The braille-sim cache directory (not created here)."""
    env = os.environ.get("BRAILLE_SIM_CACHE")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "braille-sim"


def code_digest():
    """sha256 over the package version and the sources of the packages that compute items."""
    h = hashlib.sha256()
    try:
        h.update(metadata.version("braille-sim").encode())
    except metadata.PackageNotFoundError:
        h.update(b"uninstalled")
    here = Path(__file__).resolve().parent.parent
    for package in PACKAGES:
        for path in sorted((here / package).rglob("*.py")):
            h.update(str(path.relative_to(here)).encode())
            h.update(path.read_bytes())
    return h.hexdigest()


def device_key(config, surface_checksum):
    """The key of a device build: config values, surface checksum, code."""
    return build_key(config, surface_checksum)


def build_key(section, *extra):
    """The key of what is built from the configuration ``section`` (a dataclass: a whole
    device, or only its coils) and the strings ``extra`` (a surface checksum), by this code."""
    from dotfe.units import section_to_mapping
    doc = {"format": FORMAT, "section": type(section).__name__,
           "values": section_to_mapping(section), "extra": list(extra), "code": code_digest()}
    return hashlib.sha256(json.dumps(doc, sort_keys=True, default=str).encode()).hexdigest()


def _digest(arrays):
    h = hashlib.sha256()
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(name.encode())
        h.update(str(a.dtype).encode())
        h.update(repr(a.shape).encode())
        h.update(a.tobytes())
    return h.hexdigest()


class BuildCache:
    """Items of device builds on disk. ``enabled`` False: nothing is read or written.
    ``say(text)`` hears what is built and why (a stale or corrupt entry)."""

    def __init__(self, root=None, enabled=True, say=None):
        self.root = Path(root) if root is not None else cache_root()
        self.enabled = enabled
        self.say = say if say is not None else (lambda text: None)

    @property
    def devices(self):
        return self.root / "devices"

    def path(self, key, item):
        return self.devices / key[:32] / f"{item}.npz"

    def load(self, key, item):
        """The arrays of ``item`` of build ``key``, or None (absent, or not to be trusted)."""
        if not self.enabled:
            return None
        path = self.path(key, item)
        if not path.is_file():
            return None
        try:
            with np.load(path, allow_pickle=False) as npz:
                arrays = {name: npz[name] for name in npz.files}
            meta = json.loads(str(arrays.pop(_META)))
            ok = (meta.get("key") == key and meta.get("item") == item
                  and meta.get("sha256") == _digest(arrays))
        except Exception:        # any unreadable entry (truncated zip, bad JSON, ...) is rebuilt
            ok = False
        if not ok:
            self.say(f"cache entry {path} is corrupt or stale: rebuilding it")
            return None
        return arrays

    def save(self, key, item, arrays):
        """Store ``arrays`` (name -> array) as ``item`` of build ``key``, atomically. A cache
        that cannot be written is a note, not an error: the result stands without it."""
        if not self.enabled:
            return
        path = self.path(key, item)
        arrays = {name: np.asarray(a) for name, a in arrays.items()}
        meta = json.dumps({"key": key, "item": item, "sha256": _digest(arrays), "format": FORMAT})
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{item}.", suffix=".tmp")
            with os.fdopen(fd, "wb") as fh:
                np.savez(fh, **arrays, **{_META: np.array(meta)})
            os.replace(tmp, path)
        except OSError as err:
            self.say(f"could not write the build cache at {path.parent} ({err.strerror}); "
                     "carrying on without it")

    def fetch(self, key, item, build, encode, decode, what):
        """``decode(arrays)`` of the stored ``item``, else ``build()`` (saying ``what`` is being
        built), stored as ``encode(result)``."""
        arrays = self.load(key, item)
        if arrays is not None:
            try:
                return decode(arrays)
            except (KeyError, ValueError, TypeError):
                self.say(f"cache entry {self.path(key, item)} does not fit this version: "
                         "rebuilding it")
        self.say(f"building {what} (once for this device; cached)" if self.enabled
                 else f"building {what} (--no-cache)")
        result = build()
        self.save(key, item, encode(result))
        return result

    def entries(self):
        """(directory, item names, bytes) of every stored build."""
        if not self.devices.is_dir():
            return []
        out = []
        for d in sorted(p for p in self.devices.iterdir() if p.is_dir()):
            files = sorted(d.glob("*.npz"))
            out.append((d, [f.stem for f in files], sum(f.stat().st_size for f in files)))
        return out

    def clear(self):
        """Remove every stored build; the number removed."""
        n = len(self.entries())
        if self.devices.is_dir():
            shutil.rmtree(self.devices)
        return n


def dataclass_arrays(obj):
    """A flat dataclass of numbers, flags and arrays as name -> array."""
    return {f.name: np.asarray(getattr(obj, f.name)) for f in dataclasses.fields(obj)}


def dataclass_from_arrays(cls, arrays):
    """Inverse of ``dataclass_arrays``: scalars back to int, float or bool as the fields say."""
    values = {}
    for f in dataclasses.fields(cls):
        a = arrays[f.name]
        kind = f.type if isinstance(f.type, str) else getattr(f.type, "__name__", "")
        values[f.name] = {"int": int, "float": float, "bool": bool}.get(kind, np.array)(a)
    return cls(**values)


def cached_coil_model(cache, config):
    """The ``coils.model.CoilModel`` of the coils of device ``config``, from ``cache`` (keyed by
    the coils' section alone: a new dot or surface keeps the coils)."""
    from coils.model import CoilModel, coil_model
    return cache.fetch(build_key(config.coils), "coil_model", lambda: coil_model(config.coils),
                       dataclass_arrays, lambda arrays: dataclass_from_arrays(CoilModel, arrays),
                       "the coils' field maps and crosstalk")
