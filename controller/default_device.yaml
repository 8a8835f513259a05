# braille-sim default device. Keys carry their unit; SI inside. Sources:
#   [paper] Abbasi, Chen, Aymon, Reis, "Designing a braille reader using the snap buckling of
#           bistable magnetic shells" (../shared/reference), sections 2, 3 and 5.
dot:
  thickness_mm: 0.2        # inside the paper's feasible box t in [0.1, 0.325] mm (Fig. 3e)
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
  coil:
    inner_radius_mm: 0.3
    outer_radius_mm: 1.1
    length_mm: 4.0
    gap_to_dot_mm: 0.3
    wire_awg: 40
    fill_factor: 0.55
  core:
    enabled: false
    radius_mm: 0.28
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
    cells_per_line: 20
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
