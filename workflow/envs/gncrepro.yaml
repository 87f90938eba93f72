# Software of every rule, for `snakemake --use-conda` (optional: the README's pip install into a
# virtual environment is the supported route; both give the same packages as pyproject.toml).
# The gncrepro library itself comes from the checkout: the Snakefile puts src/ on PYTHONPATH.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python>=3.11
  - numpy>=1.26
  - scipy>=1.11
  - control>=0.10.1
  - matplotlib-base>=3.8
  - jinja2>=3.1
  - pyyaml>=6
  - jsonschema>=4.18
  - sympy>=1.12
