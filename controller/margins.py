"""The margins of a whole device (``braille-sim margins``): ``cell.margins`` on the device's
line, with what costs (the coils' FE, the Monte Carlo lines' time-stepped write yield) from the
device build cache."""
import json

import numpy as np


def device_line_margins(cfg, surface=None, monte_carlo_lines=20, say=None, cache=None):
    """(``cell.margins.Margins``, the ``cell.line.Line`` they were computed on) of device
    ``cfg`` with dots from the surface file ``surface`` (default: the shipped one);
    ``cache``: a ``controller.build_cache.BuildCache`` (default: the user's)."""
    from cell.line import Line
    from cell.margins import MonteCarloYields, device_margins, monte_carlo_yields
    from controller.build_cache import BuildCache, cached_coil_model, device_key
    from dotfe.surface import ResponseSurface
    cache = cache or BuildCache(say=say)
    surface = ResponseSurface.load(surface)
    line = Line.build(cfg, surface, cached_coil_model(cache, cfg))

    def encode(y):
        return {"static": y.static, "stepped": y.stepped, "count": y.stepped_failure_count,
                "failures": json.dumps(y.stepped_failures)}

    def decode(a):
        failures = [tuple(f) for f in json.loads(str(a["failures"]))]
        return MonteCarloYields(float(a["static"]), float(a["stepped"]), failures,
                                int(np.asarray(a["count"])))

    yields = cache.fetch(device_key(cfg, surface.checksum), f"monte_carlo_{monte_carlo_lines}",
                         lambda: monte_carlo_yields(line, cfg, monte_carlo_lines), encode, decode,
                         f"the write yield over {monte_carlo_lines} Monte Carlo lines, "
                         "time-stepped")
    return device_margins(line, cfg, monte_carlo_lines, yields), line
