# braille-sim default device. Keys carry their unit; SI inside. Sources:
#   [paper] Abbasi, Chen, Aymon, Reis, "Designing a braille reader using the snap buckling of
#           bistable magnetic shells" (../shared/reference), sections 2, 3 and 5.
dot:
  # t = 0.175 mm, lambda = 0.15: inside the paper's feasible box t in [0.1, 0.325] mm
  # (Fig. 3e); chosen with `braille-sim margins` as a design that works with the cored coil
  # and the chamber levels below (t = 0.2 mm does not: its B_c under -60 kPa lies beyond
  # the surface's 0.9 P_cr table for many scattered dots, and the air coil is too weak)
  thickness_mm: 0.175
  prestretch: 0.15         # [paper] section 3.3: lambda = 0.15 used with pneumatic loading
  diameter_mm: 1.45        # [paper] section 2: D in [1.4, 1.6] mm, model dot 1.45 mm
material:
  youngs_modulus_MPa: 1.76 # [paper] section 5.2
  bulk_to_shear_ratio: 100 # [paper] section 5.2: bulk modulus 100 G, G = E / 3
  remanence_T: 0.1689      # [paper] section 5.1: B^r = mu0 M, M = 134.4 kA/m
mesh:
  elements_through_thickness: 6   # 6 -> 12 changes h, B_c, F by under 2 % (tests/test_convergence.py)
  max_aspect_ratio: 1.0
  imperfection_ratio: 0.01 # [paper] section 5.2: initial perturbation 0.01 t
# coils: see coils/config.py for the source of each default
coils:
  # The coil and core were widened (bore 0.3 -> 0.6 mm, core 0.28 -> 0.58 mm, outer 1.1 -> 1.2
  # mm, leaving 0.1 mm between neighbouring windings at the 2.5 mm dot pitch) once the core's
  # saturation was modelled: the thin core gave 208 mT at the full pulse, not the 422 mT its
  # field per ampere at 1 A promised, too little for the scattered dots (`braille-sim margins`)
  coil:
    inner_radius_mm: 0.6
    outer_radius_mm: 1.2
    length_mm: 4.0
    gap_to_dot_mm: 0.3
    wire_awg: 40
    fill_factor: 0.55
  core:                    # a soft-iron core in the bore: 379 mT at the dot at the full pulse (4.6 A), saturating
    enabled: true
    radius_mm: 0.58
    length_mm: 4.0
    relative_permeability: 1000.0
    saturation_polarization_T: 2.15
  supply:
    voltage_V: 24.0
    source_resistance_ohm: 0.5
    bulk_capacitance_uF: 4700.0
    bulk_esr_mohm: 30.0
  bridge:
    on_resistance_mohm: 50.0
    threshold_voltage_V: 2.0
    gate_drive_V: 10.0
    diode_forward_voltage_V: 0.8
    switching_time_us: 0.1
  pulse:
    mode: voltage
    width_us: 200.0
    current_setpoint_A: 3.0
    chopper_band_A: 0.3
    slot_gap_us: 100.0
  layout:
    dot_pitch_mm: 2.5
    cell_pitch_mm: 6.2
    line_pitch_mm: 10.0
    cells_per_line: 40       # the common 40-cell display line
    dot_diameter_mm: 1.45
    weighting: slope
  limits:
    max_simultaneous_coils: 4
    max_supply_current_A: 5.0
    max_rail_droop_V: 2.0
    max_coil_temperature_rise_K: 40.0
    min_battery_life_h: 8.0
  battery:
    capacity_mAh: 3000.0
    voltage_V: 3.7
    converter_efficiency: 0.85
    baseline_power_mW: 50.0
  session:
    lines_per_minute: 6.0
    duration_h: 4.0
    thermal_resistance_K_per_W: 150.0
  critical_field_mT: 100.0
# cell: see cell/dots.py, cell/pneumatics.py and cell/config.py for the source of each default
cell:
  scatter:                  # manufacturing scatter of each dot's design (seeded): design choice
    thickness_std_mm: 0.005
    prestretch_std: 0.005
    seed: 1
  dynamics:
    density_kg_per_m3: 2360.0   # rule of mixtures, VPS-32 + 18.7 vol % NdPrFeB (paper section 4.1)
    damping_ratio: 0.1          # design choice
  chamber:                  # the line's chamber (split per cell with chamber_layout: cell)
    base_volume_mm3: 5000.0     # 40 cells x 6.2 mm x 10 mm x 2 mm: design choice
    polytropic_exponent: 1.0    # isothermal: wall heat exchange in ~18 ms
    temperature_K: 293.15
    atmosphere_pressure_kPa: 101.325
    supply_gauge_pressure_kPa: 40.0    # read and set level; [paper] section 3.3, |dP| >= 40 kPa
    vacuum_gauge_pressure_kPa: -40.0   # erase level; [paper] section 3.3 (suction lowers B_c);
                                       # -40 kPa keeps 15 % below the smallest scattered
                                       # effective P_cr (suction goes asymmetric, n = 1, at
                                       # 55 kPa for the nominal dot, not at P_cr = 62 kPa; at
                                       # -45 kPa suction alone erased 2 dots in 20 lines)
    supply_valve:               # ISO 6358 sonic conductance and critical ratio: design choice,
      conductance_dm3_per_s_bar: 0.08  # order of miniature 2/2 solenoid valves
      critical_ratio: 0.4
      subsonic_exponent: 0.5
    vacuum_valve:
      conductance_dm3_per_s_bar: 0.08
      critical_ratio: 0.4
      subsonic_exponent: 0.5
    vent_valve:
      conductance_dm3_per_s_bar: 0.08
      critical_ratio: 0.4
      subsonic_exponent: 0.5
    leak_conductance_dm3_per_s_bar: 0.0
    leak_critical_ratio: 0.5
    laminar_ratio: 0.999
  chamber_layout: line      # "line": one chamber under the line (three valves per line);
                            # "cell": one per cell, 1/cells of its volume and conductances: design choice
  reading:
    finger_force_mN: 50.0       # [paper] section 2: a reading finger's force
# firmware: the refresh state machine's timing and guards, design choices (controller/firmware.py)
firmware:
  tick_us: 50.0                 # a 20 kHz control loop
  sensor_period_ms: 1.0         # a 1 kHz chamber pressure sensor
  sensor_resolution_kPa: 0.1
  settle_band_kPa: 1.0          # settled: samples within this of the level
  settle_samples: 3             # ... this many in a row
  settle_timeout_s: 0.5         # a chamber that does not settle by then is a fault
  crosstalk_guard: 0.5          # an unselected dot may get this fraction of the smallest B_c
  field_guard: 0.0              # a selected dot gets the largest B_c times (1 + this)
