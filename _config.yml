title: "Vibration of a multi-layer railway car floor"
author: "The floor-vibration book team"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [".venv", "**/.venv", "tests", "README.md", "_build", "**/.ipynb_checkpoints", ".ci", "floorlib", "tools", ".pytest_cache", ".ruff_cache", "**/__pycache__", "build/failed", "build/.partial"]

execute:
  execute_notebooks: "off"

parse:
  myst_enable_extensions: ["amsmath", "dollarmath", "colon_fence", "deflist"]

bibtex_bibfiles:
  - book/references.bib

repository:
  url: https://github.com/floor-vibration/floor-book
  branch: main

html:
  use_repository_button: false
  use_issues_button: false
  use_download_button: true   # pages in build/ are the executed notebooks: the button gives those
  comments:
    hypothesis: false
    utterances: false

# No launch buttons, no thebe: they would fetch from Binder/Colab/CDNs (the book works offline).
launch_buttons:
  notebook_interface: ""
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  deepnote_url: ""
  thebe: false

sphinx:
  extra_extensions:
    - sphinx-mathjax-offline
    - sphinx_exercise
  local_extensions:
    book_ext: tools   # tools/book_ext.py: cross-page glue tracked by Sphinx, failed glue shown, no thebe
    designer_ext: tools   # tools/designer_ext.py: writes the "Design your floor" page's data from floorlib
  config:
    keep_warnings: true   # a warning also shows in the page, so tools/check_html.py sees it
    numfig: true
    math_numfig: true
    math_eqref_format: "Eq. {number}"
    nb_merge_streams: true
    html_show_copyright: true
    html_static_path: ["_static"]
    html_css_files: ["book.css"]
    suppress_warnings: []
