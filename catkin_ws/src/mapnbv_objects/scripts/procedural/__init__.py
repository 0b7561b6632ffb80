"""Procedural closed triangle meshes for MAP-NBV test and training objects.

Modules: builder (Builder: closed parts, normalisation), surfaces (vertex/face arrays of
icospheres, displaced blobs, superquadrics, rounded boxes, prisms, tubes, tori), mesh_io
(check_mesh, OBJ / PLY), one module per family of classes, catalog (class list and
make_object) and generation (batch output with manifest, optionally in parallel).
scripts/generate_objects.py is the CLI and the backwards compatible facade.
"""
