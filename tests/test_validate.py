"""``shipsim validate --quick``: every case runs, passes, and lands in one report."""

import re

import pytest

from shipsim import validate as V
from shipsim.cli import main


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("validation")
    rc = main(["validate", "--quick", "--out", str(out)])
    return rc, out


def test_quick_validation_passes_and_writes_one_report(quick_report):
    rc, out = quick_report
    assert rc == 0
    text = (out / "validation_report.md").read_text()
    for name in V.CASES:
        assert f'<a id="{name}"></a>' in text
    assert "**FAIL**" not in text
    for fig in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text):
        assert (out / fig).stat().st_size > 10_000, fig
    # every check row names a tolerance and a verdict
    rows = [r for r in text.splitlines() if r.startswith("| ") and r.count("|") == 8
            and not r.startswith("| quantity")]
    assert len(rows) >= 40
    assert all(r.split("|")[6].strip() in ("pass", "-") for r in rows)


def test_a_failed_check_fails_the_command(tmp_path, monkeypatch, capsys):
    def failing(out, quick):
        return V.CaseResult("waves", "Waves", [V.Check("x", 2.0, 1.0, "1%", "-", False)], [],
                            [])

    monkeypatch.setitem(V.CASES, "waves", failing)
    assert main(["validate", "--quick", "--cases", "waves", "--out", str(tmp_path)]) == 1
    assert "FAILED waves: x" in capsys.readouterr().out
    assert "**FAIL**" in (tmp_path / "validation_report.md").read_text()


def test_unknown_case_is_refused_with_the_names(tmp_path, capsys):
    assert main(["validate", "--cases", "wave", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "unknown" in err and "parametric_roll" in err
