site_name: Aperture
site_description: A Vulkan compute path tracer and research testbed for the CIS 565 scene format
docs_dir: docs
site_dir: site
use_directory_urls: false
theme:
  name: mkdocs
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
      - Validation and references: guide/validation.md
      - Numerical robustness: guide/robustness.md
      - Performance variants: guide/performance.md
      - How to add a variant: guide/add-a-variant.md
      - Measured throughput: guide/measured.md
      - Architecture and layout: guide/architecture.md
      - Tests: guide/tests.md
      - Running on the GPU machine: guide/gpu-machine.md
      - Status in full: guide/status.md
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
