site_name: Aperture
site_description: A Vulkan compute path tracer and research testbed for the CIS 565 scene format
docs_dir: docs
site_dir: site
use_directory_urls: false
theme:
  name: mkdocs
# The Python API pages (docs/api/) are generated from the docstrings under python/ by
# mkdocstrings (Debian: mkdocstrings, mkdocstrings-python-handlers); the docstrings are plain
# prose, so they are not parsed for a docstring style.
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [python]
          options:
            docstring_style: null
            show_source: false
            show_root_heading: true
            heading_level: 3
            members_order: source
            filters: ["!^_"]
markdown_extensions:
  - toc:
      permalink: false
  - tables
  - fenced_code
nav:
  - Home: index.md
  - User guide:
      - Rendering: guide/rendering.md
      - Scene format: guide/scene-format.md
      - Scene editions: scene-editions.md
      - Materials and light transport: guide/materials.md
      - Meshes: guide/meshes.md
      - Media: guide/media.md
      - Depth of field: guide/depth-of-field.md
      - Interactive viewer: guide/viewer.md
      - Multi-device rendering: guide/multi-device.md
      - Experiments: guide/experiments.md
      - From Python: guide/python.md
      - Validation and references: guide/validation.md
      - Numerical robustness: guide/robustness.md
      - Performance variants: guide/performance.md
      - How to add a variant: guide/add-a-variant.md
      - Measured throughput: guide/measured.md
      - Architecture and layout: guide/architecture.md
      - Tests: guide/tests.md
      - Running on the GPU machine: guide/gpu-machine.md
      - Status in full: guide/status.md
  - Python API:
      - aperture: api/aperture.md
      - aperture_tools: api/aperture_tools.md
  - Performance:
      - Stored results: performance.md
      - Every table: charts/report.md
  - Validation:
      - Validation measurements: validation.md
      - Upstream corpus against Mitsuba 3: validation-corpus.md
  - Notes:
      - Index: notes/index.md
      - Megakernel on lavapipe, first probes: notes/megakernel-lavapipe.md
      - Kernel builds, placement, regeneration: notes/kernel-builds.md
      - Wavefront and material sort: notes/wavefront.md
      - Media and motion blur: notes/media-motion-blur.md
      - Light sampling and error per sample: notes/sampling-error.md
      - Ceiling kernel and H100 break-down: notes/ceiling.md
      - Adaptive sampling: notes/adaptive-sampling.md
