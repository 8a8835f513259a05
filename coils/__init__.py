"""Solenoids under the dots, their drive circuits and the power budget.

- ``coils.config``: the ``coils`` section of the device configuration (``CoilSystemConfig``).
- ``coils.field``, ``coils.inductance``, ``coils.geometry``: the air-core coil's field
  (exact loop sums), inductance, resistance, turns.
- ``coils.effective``: the field a dot feels (slope-weighted B_z) and the line's crosstalk.
- ``coils.model``: all of that for one configuration (``coil_model``).
- ``coils.spice`` (the only PySpice user) and ``coils.drive``: H-bridge transients in
  ngspice, cached in a pulse library, with their energy balance.
- ``coils.power`` and ``coils.power_table``: the power budget and its text form (the
  ``power`` subcommand is ``controller.cli.power``).
"""
