"""The generated reference pages in docs/ are those the code makes now."""

from __future__ import annotations

from pathlib import Path

import pytest

from shipsim.reference import PAGES, main

DOCS = Path(__file__).resolve().parents[1] / "docs"


@pytest.mark.parametrize("name", sorted(PAGES))
def test_committed_page_is_current(name):
    committed = (DOCS / name).read_text()
    assert committed == PAGES[name]() + "\n", (
        f"docs/{name} is stale: run .venv/bin/python -m shipsim.reference --write docs")


def test_pages_name_every_key_and_metric():
    ref = PAGES["config_reference.md"]()
    for key in ("`fidelity.mesh`", "`fidelity.pressure_quadrature`", "`sea_state.hs`",
                "`reward.soc_price`", "`ppo.learning_rate`"):
        assert key in ref, key
    gl = PAGES["glossary.md"]()
    for name in ("`h_over_r`", "`above_mcr`", "`fuel_equivalent`", "`charge_sustained`"):
        assert name in gl, name


def test_write(tmp_path):
    assert main(["--write", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(PAGES)
