# Table of contents: numbered parts. Executed notebooks live in build/ (made by tools/build_book.py).
format: jb-book
root: book/intro
parts:
  - caption: The floor and the model
    numbered: true
    chapters:
      - file: book/floor_model
        sections:
          - file: build/notebooks/floor_schematics
  - caption: Derivation
    numbered: true
    chapters:
      - file: book/derivation
        sections:
          - file: build/derivation/lagrange
          - file: build/derivation/transfer_functions
  - caption: Bench identification
    numbered: true
    chapters:
      - file: book/bench
        sections:
          - file: build/notebooks/bench
  - caption: Responses
    numbered: true
    chapters:
      - file: book/responses
        sections:
          - file: build/notebooks/time_response_v2
          - file: build/notebooks/time_response_v2_bench
          - file: build/notebooks/layer_afr_v1
          - file: build/notebooks/layer_afr_v2
          - file: build/notebooks/afr_comparison
  - caption: Resonance maps
    numbered: true
    chapters:
      - file: book/resonance
        sections:
          - file: build/notebooks/resonance_maps
  - caption: Comfort and design
    numbered: true
    chapters:
      - file: book/comfort
        sections:
          - file: build/notebooks/comfort_design
  - caption: Beyond the paper
    numbered: true
    chapters:
      - file: book/beyond
        sections:
          - file: build/notebooks/sensitivity
          - file: build/notebooks/performance
          - file: build/notebooks/inverse_fit
      - file: book/designer
  - caption: Reproduction scorecard
    numbered: true
    chapters:
      - file: book/scorecard
        sections:
          - file: build/notebooks/scorecard
  - caption: References
    chapters:
      - file: book/references
