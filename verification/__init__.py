"""Verification cases: one module per case, each exposing ``CASE``.

Modules import only what their case needs, so discovering the cases stays cheap; heavy
imports (gmsh, scikit-fem) belong inside ``compute``.
"""
