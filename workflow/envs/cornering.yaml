# Software of every rule (used with --software-deployment-method conda; the default run uses
# the project's .venv). Mirrors the pins of pyproject.toml.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - pip
  - pip:
      - numpy==2.4.6
      - scipy==1.17.1
      - pyyaml==6.0.3
      - jsonschema==4.26.0
      - matplotlib==3.11.2
      - jinja2==3.1.6
      - pandas==3.1.2
