"""``braille-sim cache info|clear``: the device build cache (``controller.build_cache``) and
the SPICE pulse library (``coils.drive``), what they hold and how to empty them."""


def register(sub):
    p = sub.add_parser("cache", help="the device build cache: what it holds, or empty it",
                       description="Built devices (coil field maps and crosstalk, the dots' "
                                   "dynamic thresholds) are cached on disk, keyed by the "
                                   "device's values, the surface's checksum and the code; "
                                   "SPICE transients in the pulse library.")
    p.add_argument("action", choices=("info", "clear"), help="info: list; clear: remove all")
    p.set_defaults(run=run)
    return p


def _size(path):
    files = [f for f in path.rglob("*") if f.is_file()] if path.is_dir() else []
    return len(files), sum(f.stat().st_size for f in files)


def run(args):
    from coils.drive import default_library_dir
    from controller.build_cache import BuildCache
    cache = BuildCache()
    pulses = default_library_dir()
    if args.action == "clear":
        import shutil
        builds = cache.clear()
        count, _ = _size(pulses)
        if pulses.is_dir():
            shutil.rmtree(pulses)
        print(f"removed {builds} device builds from {cache.devices} and {count} files of the "
              f"pulse library {pulses}")
        return 0
    entries = cache.entries()
    total = sum(size for _, _, size in entries)
    print(f"device builds: {cache.devices} ({len(entries)} builds, {total / 1e6:.2f} MB; "
          "$BRAILLE_SIM_CACHE or $XDG_CACHE_HOME moves it)")
    for directory, items, size in entries:
        print(f"  {directory.name}  {', '.join(items)}  {size / 1e3:.0f} kB")
    count, size = _size(pulses)
    print(f"pulse library: {pulses} ({count} files, {size / 1e6:.2f} MB; "
          "$BRAILLE_SIM_PULSE_LIBRARY moves it)")
    return 0
