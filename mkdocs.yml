# The documentation site: `make docs` builds it into site/ with --strict (a broken link or a
# missing reference fails the build). It must work offline and from file://: no web fonts, no
# CDN, no analytics, and links to pages as files (use_directory_urls: false). Not the material
# theme's offline plugin: it makes search work from file:// by loading a script from unpkg.com.
# Search works when the site is served (python -m http.server -d site).
site_name: suspension
site_description: Parametric kinetostatic and Exudyn multibody studies of motorcycle rear suspensions
docs_dir: docs
site_dir: site
use_directory_urls: false
strict: true
exclude_docs: |
  hooks/

theme:
  name: material
  font: false            # no Google Fonts: the system's fonts
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
  palette:
    primary: blue grey

extra_css:
  - css/extra.css

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            extensions:
              - docs/hooks/griffe_doctests.py:DoctestsAsExamples
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            heading_level: 2
            members_order: source
            show_signature_annotations: true
            separate_signature: true

hooks:
  - docs/hooks/generated.py

markdown_extensions:
  - admonition
  - tables
  - attr_list
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.details

validation:
  anchors: warn
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Tutorials:
      - The paper's comparison: tutorials/paper-comparison.md
      - A first DoE study: tutorials/first-doe-study.md
      - Geometry sensitivity with Sobol: tutorials/sobol-sensitivity.md
      - Constrained optimisation: tutorials/optimisation.md
      - Ride comfort on random roads: tutorials/ride-comfort.md
      - Running on a Dask cluster: tutorials/dask-cluster.md
      - Nightly sweeps and baselines: tutorials/nightly.md
  - Explanations:
      - The model: explanations/model.md
      - "The paper's claims": explanations/paper-claim.md
      - The chain drive and anti-squat: explanations/chain-drive.md
      - Accuracy and step convergence: explanations/accuracy.md
      - Studies: explanations/studies.md
      - Tolerance studies: explanations/tolerances.md
      - Optimisation studies: explanations/optimisation.md
      - Ride comfort on random roads: explanations/ride-comfort.md
      - Result store and run identity: explanations/result-store.md
      - On a Dask cluster: explanations/dask.md
      - Nightly sweeps and baselines: explanations/nightly.md
      - Performance: explanations/performance.md
      - Design of the package: explanations/design.md
      - Package layout: explanations/layout.md
      - Domain numbers and sources: explanations/domain.md
  - Reference:
      - Template and study keys: reference/keys.md
      - Command line: reference/cli.md
      - Metrics and columns: reference/metrics.md
      - Exit codes: reference/exit-codes.md
  - API:
      - The facade (import suspension as s): api/facade.md
      - suspension.analysis: api/analysis.md
