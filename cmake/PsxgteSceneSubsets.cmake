# The commands each bundled scene (examples/scenes) issues, as
# `psxgte needs` reports them for the scene's trace. Between the markers
# the list is written by tools/figures.py, and checked against psxgte by
# the figures.cheap test. `psxgte report` sizes a library built with each.
# SPDX-License-Identifier: MIT
# figures:scenes
set(PSXGTE_SCENE_SUBSETS cube-saturate dusk-torus facets fog-sphere prism-obj torus-lights)
set(PSXGTE_SCENE_SUBSET_cube-saturate AVSZ3 CC MVMVA NCLIP RTPT SQR)
set(PSXGTE_SCENE_SUBSET_dusk-torus AVSZ3 MVMVA NCDS NCLIP RTPT)
set(PSXGTE_SCENE_SUBSET_facets AVSZ3 MVMVA NCCS NCLIP RTPT)
set(PSXGTE_SCENE_SUBSET_fog-sphere AVSZ3 MVMVA NCDT NCLIP RTPT)
set(PSXGTE_SCENE_SUBSET_prism-obj AVSZ3 CDP MVMVA NCLIP RTPT SQR)
set(PSXGTE_SCENE_SUBSET_torus-lights AVSZ3 MVMVA NCCT NCLIP RTPT)
# /figures
