site_name: bipedsim
site_description: A PyBullet simulator of a three-tiered planner for biped navigation.
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: google
            # Args sections name several parameters on one line ("x_m, y_m: ..."): not a warning.
            docstring_options:
              warn_unknown_params: false
              warn_missing_types: false
            show_submodules: true
            show_root_heading: false
            show_source: false
            members_order: source
            heading_level: 2
            show_signature_annotations: true
            separate_signature: true
            filters: ["!^_"]

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

# Every page under docs/ must be listed here (mkdocs --strict fails on a page left out). New topic pages go into
# "Using bipedsim" (what a user runs and reads: commands, outputs, robots, reproducing the paper) or
# "How it works" (a tier or a mechanism).
nav:
  - Home: index.md
  - Using bipedsim:
      - The step cycle: manual/step_cycle.md
      - Command reference: manual/cli.md
      - Finding worlds and robots: manual/commands.md
      - Outputs, figures and progress: manual/outputs.md
      - Robots, any URDF humanoid: manual/robots.md
      - Exit codes, signals and limits: manual/robustness.md
      - World format: manual/world_format.md
      - "Terrain: ramps, pits, rubble": manual/terrain.md
      - Real floor plans and scenarios: manual/floor_plans.md
      - Dynamic worlds: manual/dynamic_worlds.md
      - Video and live window: manual/video.md
      - Sweeps: manual/sweeps.md
      - The paper's experiments: manual/paper.md
      - Reproducing the paper: manual/reproduce_paper.md
  - How it works:
      - Sensing: manual/sensing.md
      - Route planning: manual/route_planning.md
      - Cost-to-go heuristic: manual/costtogo.md
      - Footstep planning: manual/footsteps.md
      - The biped: manual/biped.md
      - Step-cycle speed: manual/step-cycle-speed.md
      - "Buildings: body and clearance": manual/buildings.md
      - Architecture: manual/architecture.md
      - Dependencies: manual/dependencies.md
  - Benchmarks: benchmarks.md
  - API reference:
      - bipedsim: api/bipedsim.md
      - world: api/world.md
      - maps: api/maps.md
      - sensing: api/sensing.md
      - robot: api/robot.md
      - planning.route: api/planning.route.md
      - planning.costtogo: api/planning.costtogo.md
      - planning.footsteps: api/planning.footsteps.md
      - planning.kernels: api/planning.kernels.md
      - execution: api/execution.md
      - render: api/render.md
      - experiments: api/experiments.md
