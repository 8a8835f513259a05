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
  elements_through_thickness: 4
  max_aspect_ratio: 1.0
  imperfection_ratio: 0.01 # [paper] section 5.2: initial perturbation 0.01 t
