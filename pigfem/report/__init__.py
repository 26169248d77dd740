"""The verification report (HTML, Markdown, JSON, figures) and the headless PyVista renders.

Only :mod:`pigfem.report.render` and :mod:`pigfem.report.render_studies` import PyVista,
and only when they draw."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "case_cache_key": "build",
        "environment": "build",
        "run_cases": "build",
        "write_report": "build",
        "SCENES": "scenes",
        "Scene": "scenes",
        "render_scene": "scenes",
        "scene_data": "scenes",
        "can_render": "render",
    },
)
