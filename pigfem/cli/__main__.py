"""``python -m pigfem.cli``."""

from pigfem.cli import main

__all__: list[str] = []

raise SystemExit(main())
