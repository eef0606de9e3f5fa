# Jupyter Book 1.x configuration (Sphinx + myst-nb). Build: make book
title: "Electromagnetic Active Suspensions — an interactive handbook"
author: "The handbook authors"
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [_build, .venv, node_modules, _vendor, book/static, book/_ext, "**.ipynb_checkpoints", README.md, tests, bench]

execute:
  execute_notebooks: cache
  timeout: 900
  allow_errors: false
  stderr_output: show

parse:
  myst_enable_extensions: [amsmath, dollarmath, colon_fence, deflist, substitution]

bibtex_bibfiles:
  - book/references.bib

# One setting drives the repository button, the source/issue links and the launch buttons.
repository:
  url: https://github.com/em-suspension-handbook/handbook
  path_to_book: ""
  branch: main

html:
  favicon: book/static/favicon.svg
  use_repository_button: true
  use_issues_button: true
  use_edit_page_button: false
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: https://mybinder.org
  colab_url: https://colab.research.google.com

latex:
  latex_documents:
    targetname: handbook.tex

sphinx:
  local_extensions:
    dedupe_scripts: book/_ext
  extra_extensions:
    - sphinx_exercise
    - sphinx_togglebutton
  config:
    bibtex_reference_style: author_year
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
    # Served from the site itself (see `make vendor`); never from a CDN.
    html_static_path: ["_vendor", "book/static"]
    mathjax_path: mathjax/tex-chtml.js
    nb_ipywidgets_js:
      widgets/require.js: {}
      widgets/config.js: {}
      widgets/embed-amd.js:
        data-jupyter-widgets-cdn: "/"
        crossorigin: anonymous
    nb_execution_show_tb: true
    suppress_warnings: ["mystnb.unknown_mime_type"]
