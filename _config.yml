# Jupyter Book 1.x configuration (Sphinx + myst-nb). Build: make book
title: "Electromagnetic Active Suspensions — an interactive handbook"
author: "The handbook authors"
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [_build, .venv, node_modules, _vendor, book/static, book/_ext, "**.ipynb_checkpoints", README.md, tests, bench]

execute:
  execute_notebooks: cache
  # Per cell, s. A chapter runs in under 30 s, so this only bounds a stuck cell (with room for a loaded
  # machine). It also bounds the known nbclient stall (jupyter/nbclient#312: after nbclient's
  # Output-widget stand-in sends to the kernel, the reply can sit unnoticed in the shell socket until
  # the timeout, when it is read and the build goes on): 5 minutes lost at worst instead of 15.
  # The views avoid it altogether (suspension.views.controls.guarded); tools/nbval_stall.py checks.
  timeout: 300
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
    bibstyle: book/_ext
    handbook_site: book/_ext
  extra_extensions:
    - sphinx_exercise
    - sphinx_togglebutton
  config:
    # author–year in the text ("Martins et al. [2006]") and in the list (book/_ext/bibstyle.py)
    bibtex_reference_style: author_year
    bibtex_default_style: authoryear
    numfig: true
    # numbered by chapter: Fig. 2.3, Table 4.1, eq. (3.4) (the chapters' part is `numbered` in _toc.yml)
    numfig_secnum_depth: 1
    numfig_format:
      figure: "Fig. %s"
      table: "Table %s"
      code-block: "Listing %s"
      section: "Section %s"
    math_numfig: true
    math_eqref_format: "({number})"
    # Served from the site itself (see `make vendor`); never from a CDN.
    html_static_path: ["_vendor", "book/static"]
    # book/static: readouts, phone layout and the navigation-toggle fix (handbook.js); search snippets
    # without code or LaTeX (handbook-search.js, search page only, added by book/_ext/site.py);
    # widget controls: slider and number box side by side at any width, and every control that needs a
    # kernel disabled and labelled on the static pages (handbook-controls.css/.js)
    html_css_files: [handbook.css, handbook-controls.css]
    html_js_files: [handbook.js, handbook-controls.js]
    mathjax_path: mathjax/tex-chtml.js
    nb_ipywidgets_js:
      widgets/require.js: {}
      widgets/config.js: {}
      widgets/embed-amd.js:
        data-jupyter-widgets-cdn: "/"
        crossorigin: anonymous
    nb_execution_show_tb: true
    # pydata-sphinx-theme reads the colour mode from here; left empty it logs "Got invalid theme mode"
    html_context:
      default_mode: light
    suppress_warnings: ["mystnb.unknown_mime_type"]
