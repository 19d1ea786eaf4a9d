# The layer table of lumis: the one place that says which folder of src/lumis/ may use which.
#
# DESIGN.md ("The data path"): the folders of src/lumis/ are layers, each including only the layers
# before it, so that a layer (and its tests) builds without the layers after it. The order is
#
#   math -> sampling -> { samplers, image, geometry, bsdfs }   (side by side: none includes another)
#        -> textures (image, geometry)
#        -> { materials, lights }                              (side by side)
#        -> scene -> render -> apps (apps/lumis, the CLI, and python/, the Python module; not
#                                   layer libraries)
#
# This file is read by two users, so the rule is written down once:
#   - the root CMakeLists.txt, which refuses (at configure time) a layer target that links a layer
#     not allowed here, and builds the convenience target `lumis` from LUMIS_LAYERS;
#   - cmake/check_layers.cmake (the CTest test `layering`), which checks every
#     #include "lumis/<layer>/..." in the sources against the same table.
#
# LUMIS_LAYER_ALLOWS_<layer> is the complete list of the other layers that <layer> may include
# (written out in full rather than as a transitive closure, so that a reader sees the whole rule
# of a layer on one line). A layer may always include itself.
# Adding a folder to src/lumis/ means adding it here; the check reports a folder it does not know.

# Bottom to top. Libraries only: "apps" is checked but is not a library target.
set(LUMIS_LAYERS math sampling samplers image geometry bsdfs textures materials lights scene render)

set(LUMIS_LAYER_ALLOWS_math      "")
set(LUMIS_LAYER_ALLOWS_sampling  math)
# The four side-by-side layers: each on math and sampling only, never on one another.
set(LUMIS_LAYER_ALLOWS_samplers  math sampling)
set(LUMIS_LAYER_ALLOWS_image     math sampling)
set(LUMIS_LAYER_ALLOWS_geometry  math sampling)
set(LUMIS_LAYER_ALLOWS_bsdfs     math sampling)
# Textures are evaluated at surface points and read images (OpenImageIO's texture system).
set(LUMIS_LAYER_ALLOWS_textures  math sampling image geometry)
# Materials build BSDFs from textures evaluated at surface interactions; lights sit on shapes and
# may read images (environment maps). Neither knows about samplers or about the other.
set(LUMIS_LAYER_ALLOWS_materials math sampling bsdfs image geometry textures)
set(LUMIS_LAYER_ALLOWS_lights    math sampling geometry image)
set(LUMIS_LAYER_ALLOWS_scene     math sampling samplers image geometry bsdfs textures materials
                                 lights)
set(LUMIS_LAYER_ALLOWS_render    math sampling samplers image geometry bsdfs textures materials
                                 lights scene)
set(LUMIS_LAYER_ALLOWS_apps      math sampling samplers image geometry bsdfs textures materials
                                 lights scene render)
