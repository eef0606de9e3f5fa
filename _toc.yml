format: jb-book
root: book/intro
parts:
  - caption: Chapters
    numbered: true
    chapters:
      - file: notebooks/01-requirements
      - file: notebooks/02-magnetic-design
      - file: notebooks/03-converter
      - file: notebooks/04-experiments
      - file: notebooks/05-comfort
      - file: notebooks/06-cooling
      - file: notebooks/07-control
      - file: notebooks/08-corner
      - file: notebooks/09-whole-car
  - caption: Back matter
    chapters:
      - file: book/errata
      - file: book/references
  - caption: Reference
    chapters:
      - file: book/api
