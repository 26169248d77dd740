"""Discovery of the verification cases (pigfem.verify.discovery)."""

import pytest

from pigfem.core.errors import InputError
from pigfem.verify.case import Case
from pigfem.verify.discovery import discover, get_case, source_digest

CASES = discover()


def test_cases_discovered():
    assert {"shore_table_b1", "wall_force_table51", "analytical_checks"} <= set(CASES)
    assert list(CASES) == sorted(CASES)
    assert all(isinstance(c, Case) and c.name == n for n, c in CASES.items())


def test_get_case_by_name_and_unknown_names():
    assert get_case("wall_force_table51") is CASES["wall_force_table51"]
    with pytest.raises(InputError, match="unknown verification case 'no_such_case'"):
        get_case("no_such_case")


def test_source_digest_is_a_stable_sha256():
    d = source_digest()
    assert len(d) == 64 and int(d, 16) >= 0
    assert source_digest() == d
