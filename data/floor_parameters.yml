# Floor parameters of the paper's two variants (Holovashchenko et al. 2025).
# Every value carries its unit (checked on load with pint) and its source.
# "assumed: true" marks values the paper does not print; each has a one-line justification.
# floorlib converts these specific (per-area) values to lumped ones with eq. 1-7 and 19-20.

parameters:
  # --- rubber shock absorbers (layer 2) ---
  Cra:
    value: 4.8e4
    unit: N/m
    description: stiffness of one rubber shock absorber
    source: "section 5.3 example, printed as 'Cra = 4.8e4 N/m^3'; eq. 16 and 19 define Cra in N/m per absorber, so the unit is read as N/m (Table 1 prints 47 710 N/m)"
  bra:
    value: 0.4e3
    unit: N*s/m
    description: damping coefficient of one rubber shock absorber
    source: "section 5.3 example, printed as 'beta_ra = 0.4e3 N s/m^3'; eq. 18 and 20 define it per absorber in N s/m (Table 1 prints 406 N s/m)"
  Era:
    value: 4.0
    unit: 1/m^2
    description: installation density of the shock absorbers (units per m^2)
    source: "section 5.3 example; section 5.3: 4 units/m^2 is the base model 61-776"
  # --- anti-vibration membrane (layers 4 and 6) ---
  Cam:
    value: 1.03e8
    unit: N/m^3
    description: specific stiffness of the anti-vibration membrane
    source: "section 5.3 example (Table 2 prints 102 715 100 N/m for a 0.5 x 0.5 m sample)"
  bam:
    value: 1.36e3
    unit: N*s/m^3
    description: specific damping coefficient of the anti-vibration membrane
    source: "section 5.3 example (Table 2 prints 1 360 N s/m for the sample)"
  a:
    value: 0.100
    unit: m
    description: width of the membrane strips glued on the beams
    source: "Section 4, floor variant 1: 'Vibrofix ML-2.6 mm - 100 mm strips'"
  # --- floor covering (layer 7) ---
  Ccov:
    value: 2.8e8
    unit: N/m^3
    description: specific stiffness of the PVC floor covering
    source: "section 5.3 example ('Cvol'); eq. 6 calls it Ccov"
  bcov:
    value: 1.8e3
    unit: N*s/m^3
    description: specific damping coefficient of the PVC floor covering
    source: "section 5.3 example ('beta_vol'); eq. 6 calls it beta_cov"
  # --- rigid layers ---
  rho_w:
    value: 500.0
    unit: kg/m^3
    description: density of the pine beams (gamma_w in eq. 2)
    assumed: true
    source: "assumed: air-dry pine (Pinus sylvestris) is 450-550 kg/m^3; the paper does not print gamma_w"
  F:
    value: 5.0e-3
    unit: m^2
    description: cross-section area of one floor beam
    assumed: true
    source: "assumed: a 50 mm x 100 mm edged pine board (section 4 prints only '50 mm')"
  sp:
    value: 0.5
    unit: m
    description: spacing (step) of the floor beams
    assumed: true
    source: "assumed: 0.5 m puts 2 m of beam on each m^2, so Era = 4 units/m^2 is one absorber every 0.5 m along a beam"
  d:
    value: 0.020
    unit: m
    description: thickness of one plywood sheet
    source: "Section 4: 'PFA-T fire-resistant plywood 20 mm'"
  rho_p:
    value: 700.0
    unit: kg/m^3
    description: density of the plywood (gamma_p in eq. 4)
    assumed: true
    source: "assumed: birch-faced fire-retardant plywood is 650-750 kg/m^3; the paper does not print gamma_p"
  # --- load and model ---
  mp:
    value: 150.0
    unit: kg/m^2
    description: specific mass of the passenger and seat load (eq. 7)
    source: "section 5.3 example ('mp = 150 kg' with S = 1 m^2); section 5.1: 100-450 kg/m^2 from empty to 150 % load"
  S:
    value: 1.0
    unit: m^2
    description: area of the estimated floor section
    source: "section 5.3 example"

variants:
  1:
    title: five-layer floor (option No. 1)
    masses:
      - [beams, beams]
      - [plywood, plywood]
      - [load, load]
    links:
      - [absorbers, absorbers]
      - [membrane strips, membrane_strips]
      - [covering, covering]
  2:
    title: seven-layer floor (option No. 2)
    masses:
      - [beams, beams]
      - [plywood 1, plywood]
      - [plywood 2, plywood]
      - [load, load]
    links:
      - [absorbers, absorbers]
      - [membrane strips, membrane_strips]
      - [membrane layer, membrane_layer]
      - [covering, covering]

# Named override sets: paper_floor(variant, preset=NAME).
presets:
  as_printed: {}
  bench_corrected:
    Cra:
      value: 1.91e5
      unit: N/m
      source: "eq. 16 applied to Table 1 (m_w = 146.5 kg, n = 4, T = 0.087 s): 4 pi^2 m_w / (n T^2); the paper's 47 710 N/m divides by n twice"
    bra:
      value: 406.0
      unit: N*s/m
      source: "eq. 18 applied to Table 1 (delta = 0.482): 2 m_w delta / (n T), as printed"
    Cam:
      value: 3.62e+8
      unit: N/m^3
      source: "eq. 15 applied to Table 2 (m_w = 146.7 kg, T = 0.008 s) per 0.5 x 0.5 m sample area: 9.05e7 N/m / 0.25 m^2; the paper multiplies by the area (2.6e7) and the section 5.3 example uses the per-sample N/m value"
    bam:
      value: 1.056e+4
      unit: N*s/m^3
      source: "eq. 18 applied to Table 2 (delta = 0.072, T = 0.008 s): 2 m_w delta / T = 2641 N s/m per 0.25 m^2 sample"
